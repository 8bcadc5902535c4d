#pragma once
// Damaging a database file on purpose: every 4096-byte page from the third on gets bytes flipped
// (every 37th from offset 100), so that SQLite's header and schema page stay readable and its
// check finds many problems in the pages holding the data.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>

namespace rotorstudio::test {

inline void scrambleDataPages(const std::filesystem::path& file) {
  constexpr std::size_t kPage = 4096;
  std::string bytes(std::filesystem::file_size(file), '\0');
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  f.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  for (std::size_t page = 2; page < bytes.size() / kPage; ++page) {
    for (std::size_t k = 100; k < 4000; k += 37)
      bytes[page * kPage + k] = static_cast<char>(bytes[page * kPage + k] ^ 0x5a);
  }
  f.seekp(0);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace rotorstudio::test
