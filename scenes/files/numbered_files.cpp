#include "scenes/files/numbered_files.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace tinydem {

namespace fs = std::filesystem;

std::vector<std::pair<int, std::string>> numbered_files(const std::string& dir, const std::string& stem,
                                                        const std::string& ext) {
  std::vector<std::pair<int, std::string>> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= stem.size() + ext.size() + 1 || name.rfind(stem, 0) != 0) continue;
    if (name.compare(name.size() - ext.size() - 1, std::string::npos, "." + ext) != 0) continue;
    const std::string digits = name.substr(stem.size(), name.size() - stem.size() - ext.size() - 1);
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    out.emplace_back(std::atoi(digits.c_str()), entry.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string numbered_name(const std::string& stem, int number, const std::string& ext) {
  char digits[16];
  std::snprintf(digits, sizeof digits, "%06d", number);
  return stem + digits + "." + ext;
}

}  // namespace tinydem
