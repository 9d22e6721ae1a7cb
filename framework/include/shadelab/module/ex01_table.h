// Framework internals: students need not read this.
// The table through which the host calls an implementation module's exercise-01
// functions. framework/module/ex01_entry.cpp fills it inside each module.
#pragma once

#include "shadelab/api/ex01_color.h"

namespace shadelab {

struct Ex01Table {
  decltype(&ex01::drawParallelogram) drawParallelogram;
  decltype(&ex01::drawColoredMesh3f) drawColoredMesh3f;
  decltype(&ex01::drawColoredMesh3ub) drawColoredMesh3ub;
  decltype(&ex01::setShadeModel) setShadeModel;
  decltype(&ex01::floatToUnorm8) floatToUnorm8;
  decltype(&ex01::unorm8ToFloat) unorm8ToFloat;
  decltype(&ex01::provokingVertex) provokingVertex;
  decltype(&ex01::interpolateSmooth) interpolateSmooth;
};

}  // namespace shadelab

extern "C" const shadelab::Ex01Table* shadelab_ex01_table();
