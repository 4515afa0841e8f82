#pragma once
// Reader of [render].

#include "section_readers.hpp"

namespace formsim::scenarios {

/// [render]: frame size and rate, camera, overlays.
RenderDef readRender(TableReader& table);

}  // namespace formsim::scenarios
