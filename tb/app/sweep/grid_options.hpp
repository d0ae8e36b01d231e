#pragma once
// `normgen sweep`'s grid options read into the engine's grid, with their defaults (the variant's
// preset) and checks, in the order the command checks them: for the command (sweep_request) and the
// Python module's normgen.sweep alike. SystemC-free.
#include <normgen/explore/sweep_grid.hpp>
#include "app/common/option_values.hpp"

namespace normgen::tb {

explore::SweepGrid sweep_grid_of(const OptionValues& o);

}  // namespace normgen::tb
