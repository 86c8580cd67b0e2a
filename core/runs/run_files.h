// File names and seeds of the runs of one setting (COMPONENTS.md §2.9: dotRL names batch files
// `name-1.ext`, `name-2.ext`, ...; rlbridge keeps that and adds the aggregate beside them).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>

namespace rlbridge {

// Run k (1-based) of a report `returns.csv` writes `returns-k.csv`; a name without an
// extension gets the suffix at its end.
std::filesystem::path PerRunPath(const std::filesystem::path& report, int run);

// `returns.csv` -> `returns-aggregate.csv` (extension ".csv") or `returns-aggregate.tex` (".tex").
std::filesystem::path AggregatePath(const std::filesystem::path& report, std::string_view extension);

// Run k (1-based) uses seed master + (k - 1), wrapping modulo 2^64: run 1 is the single run with
// that seed, and any run can be repeated alone with `--seed master+k-1 --runs 1`.
std::uint64_t RunSeed(std::uint64_t master_seed, int run);

}  // namespace rlbridge
