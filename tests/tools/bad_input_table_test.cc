// The bad-input regression table: every row run through the dsloc program in a fresh folder;
// exit code, message, untouched inputs, absent outputs and no temporary left behind.
// Source: dsloc input rules (README.md: exit 2, file + key path + what was expected).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "tests/tools/bad_input_case.h"

namespace dsloc::bad_input {
namespace {

namespace fs = std::filesystem;

std::vector<Case> AllCases() {
  std::vector<Case> all;
  for (auto part :
       {OutputCases, RenderCases, CapCases, SizeCases, ScenarioCases, FileCases, CarmenCases}) {
    for (Case& c : part()) all.push_back(std::move(c));
  }
  return all;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Outcome {
  int exit_code = -1;
  std::string err;
};

// Runs `command` with sh in `dir`; stderr captured (stdout discarded).
Outcome RunIn(const fs::path& dir, const std::string& command) {
  const fs::path err = dir / ".stderr.txt";
  const std::string cmd =
      "cd '" + dir.string() + "' && (" + command + ") >/dev/null 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.err = Slurp(err);
  fs::remove(err);
  return o;
}

fs::path FreshFolder(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "bad_input_table" / name;
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  return dir;
}

void WriteFiles(const fs::path& dir, const std::map<std::string, std::string>& files) {
  for (const auto& [name, text] : files) {
    fs::create_directories((dir / name).parent_path());
    std::ofstream(dir / name, std::ios::binary) << text;
  }
}

// Names in `dir` (recursively) that a safe write leaves behind after a failure.
std::vector<std::string> Leftovers(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp-dsloc-") != std::string::npos ||
        name.find(".partial-") != std::string::npos) {
      out.push_back(name);
    }
  }
  return out;
}

// `{dsloc}` and `{src}` in a setup command: the program and the source tree.
std::string Expand(std::string text) {
  for (const auto& [key, value] :
       std::map<std::string, std::string>{{"{dsloc}", DSLOC_CLI}, {"{src}", DSLOC_SOURCE_DIR}}) {
    for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key)) {
      text.replace(at, key.size(), value);
    }
  }
  return text;
}

// What went wrong with one case (empty: it passed).
std::vector<std::string> Check(const Case& c) {
  std::vector<std::string> bad;
  const fs::path dir = FreshFolder(c.cls + "_" + c.name);
  WriteFiles(dir, BaseFiles());
  WriteFiles(dir, c.files);
  if (!c.setup.empty()) {
    const Outcome o = RunIn(dir, Expand(c.setup));
    if (o.exit_code != 0) return {"setup failed: " + c.setup + "\n" + o.err};
  }
  std::map<std::string, std::string> before;
  for (const std::string& f : c.unchanged) {
    if (fs::is_regular_file(fs::symlink_status(dir / f))) before[f] = Slurp(dir / f);
  }
  const Outcome o = RunIn(dir, std::string(DSLOC_CLI) + " " + c.args);
  if (o.exit_code != c.exit_code) {
    bad.push_back("exit " + std::to_string(o.exit_code) + ", expected " +
                  std::to_string(c.exit_code) + "; stderr: " + o.err);
  }
  if (o.err.find(c.message) == std::string::npos) {
    bad.push_back("stderr lacks '" + c.message + "': " + o.err);
  }
  for (const std::string& f : c.unchanged) {
    const fs::file_status s = fs::symlink_status(dir / f);
    if (!fs::exists(s)) {
      bad.push_back(f + " was removed");
    } else if (before.count(f) > 0) {
      if (!fs::is_regular_file(s) || Slurp(dir / f) != before[f]) bad.push_back(f + " changed");
    } else if (fs::is_regular_file(s)) {
      bad.push_back(f + " (not a regular file) was replaced by a regular file");
    }
  }
  for (const std::string& f : c.absent) {
    if (fs::exists(fs::symlink_status(dir / f))) bad.push_back(f + " was left behind");
  }
  for (const std::string& f : Leftovers(dir)) bad.push_back("temporary " + f + " left behind");
  return bad;
}

std::string NameOf(const Case& c) { return c.cls + "/" + c.name; }

// Every row, two at a time (each starts the program; most of a row's time is its start-up).
TEST(BadInputTable, EveryRowIsRejectedCleanly) {
  const std::vector<Case> all = AllCases();
  std::vector<std::vector<std::string>> problems(all.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < all.size(); i = next++) problems[i] = Check(all[i]);
  };
  std::thread a(work), b(work);
  a.join();
  b.join();
  std::map<std::string, std::pair<int, int>> per_class;  // rows, passed
  for (std::size_t i = 0; i < all.size(); ++i) {
    ++per_class[all[i].cls].first;
    if (problems[i].empty()) ++per_class[all[i].cls].second;
    for (const std::string& p : problems[i]) {
      ADD_FAILURE() << NameOf(all[i]) << ": dsloc " << all[i].args << "\n  " << p;
    }
  }
  std::cout << "bad-input table: " << all.size() << " rows\n";
  for (const auto& [cls, n] : per_class) {
    std::cout << "  " << cls << ": " << n.first << " rows, " << n.second << " passed\n";
  }
}

TEST(BadInputTable, HasAtLeast150UniqueRowsInEveryClass) {
  std::map<std::string, int> per_class;
  std::set<std::string> names;
  const std::vector<Case> all = AllCases();
  for (const Case& c : all) {
    ++per_class[c.cls];
    EXPECT_TRUE(names.insert(NameOf(c)).second) << "duplicate row " << NameOf(c);
    EXPECT_FALSE(c.message.empty()) << NameOf(c);
    EXPECT_EQ(c.exit_code, 2) << NameOf(c);
  }
  EXPECT_GE(all.size(), 150u);
  for (const char* cls : {"output", "cap", "seed", "placement", "schedule", "robot", "world",
                          "carmen", "file", "yaml", "map_server", "fault"}) {
    EXPECT_GE(per_class[cls], 3) << cls;
  }
}

// The base files are good input: each case's failure comes from what the case changes.
TEST(BadInputTable, BaseFilesAreAccepted) {
  const fs::path dir = FreshFolder("base");
  WriteFiles(dir, BaseFiles());
  const std::string cli = DSLOC_CLI;
  Outcome o = RunIn(dir, cli + " sim sim.yaml --trace out.jsonl");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  o = RunIn(dir, cli + " run loop.yaml");
  EXPECT_NE(o.exit_code, 2) << o.err;
  o = RunIn(dir, cli + " map build log.log -o built.yaml --no-registration");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  o = RunIn(dir, cli + " map compare map.yaml map.yaml --diff d.png");
  EXPECT_EQ(o.exit_code, 0) << o.err;
}

}  // namespace
}  // namespace dsloc::bad_input
