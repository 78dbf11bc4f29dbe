// Runs the gnuplot program on a script in a folder, with variables set on its command line; the
// error names what went wrong (not installed, or gnuplot's own message).
// Source: POSIX fork/execvp/waitpid, pipe(2); gnuplot 5.4 manual (-e, pngcairo, svg).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace dsloc {

// True when an executable `gnuplot` is on PATH.
bool GnuplotAvailable();
// Runs `gnuplot -e 'k="v"; ...' script` with `dir` as working folder; InputError with gnuplot's
// stderr when it fails, or with how to install it when it is missing.
void RunGnuplot(const std::string& dir, const std::string& script,
                const std::vector<std::pair<std::string, std::string>>& variables);
// The message for a missing gnuplot.
std::string GnuplotMissingMessage();

}  // namespace dsloc
