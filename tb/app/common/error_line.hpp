#pragma once
// Every error is one line `normgen COMMAND: error: ...`: a control character in a value the user
// gave (a newline in a file name) is shown escaped, so it cannot split or forge a message.
#include "output/one_line.hpp"

namespace normgen::cli {

using output::one_line;

}  // namespace normgen::cli
