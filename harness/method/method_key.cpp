#include "harness/method/method_key.hpp"

#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "harness/core/error.hpp"

namespace rgbd {
namespace {

namespace fs = std::filesystem;

std::string stem_of(const std::string& path) {
  std::string stem = std::filesystem::path(path).stem().string();
  const size_t so = stem.find(".so");  // libfoo.so.1 -> libfoo
  if (so != std::string::npos) stem = stem.substr(0, so);
  if (stem.rfind("lib", 0) == 0 && stem.size() > 3) stem = stem.substr(3);
  for (char& c : stem)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
  return stem.empty() ? "method" : stem;
}

}  // namespace

std::string default_method_label(const std::string& key) {
  if (key.rfind(kPluginPrefix, 0) == 0) return stem_of(key.substr(std::string(kPluginPrefix).size()));
  if (key.rfind(kExecPrefix, 0) == 0) {
    const auto words = split_command(key.substr(std::string(kExecPrefix).size()));
    for (const auto& w : words) {
      const std::string ext = std::filesystem::path(w).extension().string();
      for (const char* script : {".py", ".sh", ".jl", ".R", ".js", ".rb", ".pl", ".lua"})
        if (ext == script) return stem_of(w);
    }
    return stem_of(words.front());
  }
  return key;
}

std::string plugin_key(const std::string& path) {
  std::string p = fs::path(path).lexically_normal().string();
  if (!p.empty() && p.find('/') == std::string::npos) p = "./" + p;
  return kPluginPrefix + p;
}

std::string isolated_plugin_key(const std::string& path) {
  std::string exe;
  if (const char* env = std::getenv("RGBD_BENCH_EXE")) exe = env;
  if (exe.empty()) {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec && self.filename() == "rgbd-bench") exe = self.string();
  }
  if (exe.empty()) throw ConfigError("isolate: cannot tell where the rgbd-bench executable is (set RGBD_BENCH_EXE)");
  return kExecPrefix + join_command({exe, "serve", plugin_key(path)});
}

std::vector<std::string> split_command(const std::string& command) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  char quote = 0;
  for (size_t i = 0; i < command.size(); ++i) {
    const char c = command[i];
    if (quote) {
      if (c == quote)
        quote = 0;
      else if (c == '\\' && quote == '"' && i + 1 < command.size())
        word += command[++i];
      else
        word += c;
    } else if (c == '\'' || c == '"') {
      quote = c, in_word = true;
    } else if (c == '\\' && i + 1 < command.size()) {
      word += command[++i], in_word = true;
    } else if (c == ' ' || c == '\t') {
      if (in_word) words.push_back(word), word.clear(), in_word = false;
    } else {
      word += c, in_word = true;
    }
  }
  if (quote) throw ConfigError("exec command '" + command + "': unterminated quote");
  if (in_word) words.push_back(word);
  if (words.empty()) throw ConfigError("exec method: the command is empty");
  return words;
}

std::string join_command(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) {
    if (!out.empty()) out += ' ';
    const bool plain = !w.empty() && w.find_first_of(" \t'\"\\") == std::string::npos;
    if (plain) {
      out += w;
      continue;
    }
    out += '\'';
    for (char c : w) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += '\'';
  }
  return out;
}

}  // namespace rgbd
