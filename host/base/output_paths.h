#pragma once
// No output ever replaces an input: every command that writes checks its output paths (and the
// files derived from them, such as a report's .html and .json) against every file it reads
// before it starts, so `eglider run A.toml --out A.toml` is refused instead of overwriting the
// campaign.
#include <string>
#include <vector>

namespace eglider {

// A file a command reads, with what it is for the message ("campaign file", "field file").
struct InputFile {
  std::string role;
  std::string path;
};

// The same file by filesystem identity when both exist (hard links and symlinks included),
// else the same normalised absolute path.
bool same_file(const std::string& a, const std::string& b);

// InputError "OPTION 'OUTPUT' is the ROLE 'PATH': an output never replaces an input; choose
// another path" when `output` is one of `inputs`. `option` names where the output came from
// ("--out", "the report of --out").
void refuse_output_over_inputs(const std::string& option, const std::string& output,
                               const std::vector<InputFile>& inputs);

// InputError "OPTION 'PATH': an HDF5 file; use .h5" unless `path` ends in .h5 or .hdf5: an
// HDF5 file under another name is misread by every tool that goes by the extension.
void require_hdf5_extension(const std::string& option, const std::string& path);

}  // namespace eglider
