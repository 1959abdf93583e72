#pragma once
// Reading a file named by the user without blocking or misreading: a FIFO, a character
// device (/dev/zero, a terminal), a socket or a directory given where a file is expected
// is refused with one line saying what it is, before a byte is read. The file is opened
// with O_NONBLOCK (so opening a FIFO without a writer returns at once) and its type is
// checked on the open descriptor (so a rename between a check and the read changes
// nothing). Every reader of user files (config, manifests, rows, Matrix Market files,
// inputs hashed for sweep keys) reads through this.
#include <string>

namespace rdfl {

// What `path` is when it is not a regular file: "a directory", "a FIFO", "a character
// device", …; "" for a regular file, "missing" when it does not exist.
std::string FileKind(const std::string& path);

// The whole content of `path`. Throws InputError "WHAT: …" (WHAT names the file: its path,
// or "--config 'F'") when it cannot be opened, is not
// a regular file (naming what it is), is larger than `max_bytes` (when >= 0) or a read fails.
std::string ReadRegularFile(const std::string& path, const std::string& what, long long max_bytes = -1);

}  // namespace rdfl
