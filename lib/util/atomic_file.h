// Writing a file so that readers only ever see the old content or the complete new one: a study
// resumes from the files it wrote (docs/method.md#study), and a run killed mid-write, a full disk or
// a writer that throws must never leave a truncated bed that a later run takes for a good one.
#pragma once

#include <cstdio>
#include <functional>
#include <string>

namespace pb {

// Creates `path + ".tmp-XXXXXX"` in the same folder (rename() is only atomic within one file
// system), calls `write` with it, checks for stream errors, fsyncs, and renames it over `path`.
// The new file gets the mode of the file it replaces, or 0666 minus the umask, as fopen would.
// On any failure, including an exception from `write`, the temporary file is removed and the
// target is untouched; failures of the file system throw pb::Error(Io) naming the path and the
// system's reason, exceptions from `write` are rethrown as they are.
void write_file_atomically(const std::string& path, const std::function<void(std::FILE*)>& write);

}  // namespace pb
