// Framework internals: compiled into every implementation module.
#include "shadelab/module/ex01_table.h"

extern "C" __attribute__((visibility("default"))) const shadelab::Ex01Table* shadelab_ex01_table() {
  namespace ex = shadelab::ex01;
  static const shadelab::Ex01Table table{
      &ex::drawParallelogram, &ex::drawColoredMesh3f, &ex::drawColoredMesh3ub,
      &ex::setShadeModel,     &ex::floatToUnorm8,     &ex::unorm8ToFloat,
      &ex::provokingVertex,   &ex::interpolateSmooth,
  };
  return &table;
}
