#pragma once
// `--coverage FILE` of normgen run and compare: sampling on for this process, and the UCIS XML
// database written when the command is done. A run that hits an illegal bin exits 1 with one
// line per bin on standard error.
#include <optional>
#include <string>

namespace normgen::coverage {

class CommandCoverage {
public:
    explicit CommandCoverage(std::optional<std::string> path);
    // Records the command's status in the database (its testStatus), writes FILE (InputError,
    // exit 2, when it cannot; without FILE a NORMGEN_COVERAGE_DIR database is written at exit);
    // returns the command's exit status, at least 1 after an illegal-bin hit.
    int finish(int exit_status) const;

private:
    std::optional<std::string> path_;
};

}  // namespace normgen::coverage
