// Numbered files of a run's directory: frame000012.png, particles000012.csv.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace tinydem {

// The files "<stem><number>.<ext>" in dir, by number.
std::vector<std::pair<int, std::string>> numbered_files(const std::string& dir, const std::string& stem,
                                                        const std::string& ext);
std::string numbered_name(const std::string& stem, int number, const std::string& ext);  // stem%06d.ext

}  // namespace tinydem
