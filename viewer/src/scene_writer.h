// The scene writer moved to the framework (shadelab/scene_writer.h); this
// forwarding header goes once the viewer's sources include that one.
#pragma once

#include "shadelab/scene_writer.h"
