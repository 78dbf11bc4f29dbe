// One fuzz input split into named files in a private temporary folder.
// Source: libFuzzer's entry point contract (one byte buffer per call, LLVMFuzzerTestOneInput).
#include "tests/fuzz/fuzz_files.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>

#include "core/io/input_error.h"

namespace dsloc::fuzz {

std::vector<std::string_view> SplitParts(std::string_view data, std::size_t max_parts) {
  std::vector<std::string_view> parts;
  while (parts.size() + 1 < max_parts) {
    const std::size_t at = data.find(kSeparator);
    if (at == std::string_view::npos) break;
    parts.push_back(data.substr(0, at));
    data.remove_prefix(at + kSeparator.size());
  }
  parts.push_back(data);
  return parts;
}

const std::string& PrivateFolder() {
  static const std::string folder = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern =
        std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/dsloc-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("dsloc fuzz: mkdtemp");
      std::abort();
    }
    return pattern;
  }();
  static const bool cleanup = [] {
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(folder, ec);
    });
    return true;
  }();
  (void)cleanup;
  return folder;
}

std::vector<std::string> WriteParts(const std::uint8_t* data, std::size_t size,
                                    const std::vector<std::string>& names) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string_view> parts = SplitParts(input, names.size());
  std::vector<std::string> paths;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string path = PrivateFolder() + "/" + names[i];
    if (i < parts.size()) {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out.write(parts[i].data(), static_cast<std::streamsize>(parts[i].size()));
      if (!out) {
        std::perror("dsloc fuzz: cannot write the input");
        std::abort();
      }
    } else {
      std::error_code ec;
      std::filesystem::remove(path, ec);
    }
    paths.push_back(path);
  }
  return paths;
}

void ExpectCleanOutcome(const std::function<void()>& load) {
  try {
    load();
  } catch (const InputError&) {
    // The contract for bad input: a clear error, exit 2 in the CLI.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dsloc fuzz: an exception other than InputError: %s\n", e.what());
    std::abort();
  }
}

}  // namespace dsloc::fuzz
