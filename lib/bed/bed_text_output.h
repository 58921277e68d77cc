// Writing a bed's text in chunks: the writers append one sphere at a time to a string and hand it
// to the file every 64 KiB, so a bed of 10^8 spheres is never held in memory as text at once.
#pragma once

#include <cstdio>
#include <string>

namespace pb {

// Writes `text` and empties it (errors surface at the atomic writer's close: util/atomic_file.h).
inline void write_text_chunk(std::FILE* file, std::string& text) {
  std::fwrite(text.data(), 1, text.size(), file);
  text.clear();
}

// The same once `text` has grown past 64 KiB.
inline void write_text_chunk_when_full(std::FILE* file, std::string& text) {
  if (text.size() > 65536) write_text_chunk(file, text);
}

}  // namespace pb
