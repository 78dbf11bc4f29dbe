// The rule that no output of a command is one of its inputs: compared by device and inode, so
// another name, a symlink or a hard link of an input is caught too. Source: POSIX stat(2).
#pragma once

#include <string>
#include <vector>

namespace dsloc {

// Throws InputError ("cannot write OUT: it is the input file IN") when an existing output is the
// same file (st_dev and st_ino) as an input, or when two outputs are one file. Outputs that do
// not exist yet, character devices and FIFOs pass; missing inputs are skipped.
void RefuseOutputsOverInputs(const std::vector<std::string>& outputs,
                             const std::vector<std::string>& inputs);

}  // namespace dsloc
