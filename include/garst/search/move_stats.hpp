// What a whole-plan move search did (search/crew_moves.hpp, search/stop_moves.hpp), for the
// solver's report.
#pragma once

#include <cstdint>

namespace garst::search {

struct MoveStats {
  int moves = 0;                 // moves applied
  std::int64_t evaluations = 0;  // plans (crew moves) or routes (stop moves) scored
};

}  // namespace garst::search
