// Whole-file reads and atomic writes: a reader of the target path sees the old
// file or the complete new one, never half a file.
#pragma once
#include <cstdio>
#include <functional>
#include <string>

namespace tinydem {

// Writes "<path>.tmp<pid>" in the same directory through fill, then renames it
// onto path. Every write is checked: a failed fprintf (through put), a stream
// left in error by fill, a failed flush or close (disk full), an uncreatable
// file (missing or unwritable directory) or a failed rename all remove the
// temporary file and throw std::runtime_error with the one-line message
// "<path>: cannot write: <strerror>". An exception thrown by fill also removes
// the temporary file and is passed on unchanged.
void write_file_atomically(const std::string& path, const std::function<void(std::FILE*)>& fill);

// Removes from dir the temporary files of write_file_atomically ("<name>.tmp<pid>")
// whose process no longer runs: a run killed between writing one and renaming
// it leaves it behind, and the output directory is to hold whole files only.
void remove_stale_temporaries(const std::string& dir);

// fprintf that throws std::system_error (with errno) when the write fails;
// write_file_atomically turns that into its own message naming the path.
void put(std::FILE* f, const char* format, ...) __attribute__((format(printf, 2, 3)));

// The whole content of a file. Throws std::runtime_error
// "<path>: cannot open: <strerror>" or "<path>: cannot read: <strerror>".
std::string read_file(const std::string& path);

}  // namespace tinydem
