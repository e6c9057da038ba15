// One study run as bytes, for distribute_runs (garst/study/distribute.hpp): exact, so that a run
// done in another process is the same run to the last bit. Not a file format: the bytes only
// travel between the processes of one job (CBOR, which keeps every double, NaN and infinity
// included, unlike JSON text; docs/cluster.md).
#pragma once

#include <string>

#include "garst/study/compare.hpp"
#include "garst/study/montecarlo.hpp"

namespace garst::codec {

std::string encode(const MonteCarloRun& run);
std::string encode(const CompareRun& run);
MonteCarloRun decode_montecarlo_run(const std::string& bytes);
CompareRun decode_compare_run(const std::string& bytes);

}  // namespace garst::codec
