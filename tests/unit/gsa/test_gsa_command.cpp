// `study gsa` on files: a folder or a missing file given as --design, exit status 2 with the
// reason, and the exit status of a table error (no id matching), of bootstrap 0 and of a bad
// option.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/cli/gsa_command.hpp"

namespace fs = std::filesystem;

namespace {

/// Runs `study gsa args...`; returns the exit status, stderr in `err`.
int gsa(std::vector<std::string> args, std::string& err) {
    args.insert(args.begin(), "gsa");
    std::vector<char*> argv;
    for (auto& a : args)
        argv.push_back(a.data());
    std::ostringstream e, o;
    auto* old_err = std::cerr.rdbuf(e.rdbuf());
    auto* old_out = std::cout.rdbuf(o.rdbuf());
    const int rc = gs::analysis::gsa_command(static_cast<int>(argv.size()), argv.data());
    std::cerr.rdbuf(old_err);
    std::cout.rdbuf(old_out);
    err = e.str();
    return rc;
}

void write(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

} // namespace

TEST_CASE("study gsa: a folder, a missing file, no matching id and bootstrap 0", "[gsa]") {
    const fs::path dir = fs::path(GS_BINARY_DIR) / "gsa-command-scratch";
    fs::remove_all(dir);
    fs::create_directories(dir / "folder");
    std::string design = "id,seed,replica,block,a,b\n", resp = "id,y\n";
    for (int i = 0; i < 8; ++i) {
        design += std::string("r").append(std::to_string(i)) + ",1,0,," + std::to_string(i) + "," +
                  std::to_string((i * 3) % 8) + "\n";
        resp += std::string("r").append(std::to_string(i)) + "," + std::to_string(i * i) + "\n";
    }
    write(dir / "d.csv", design);
    write(dir / "r.csv", resp);
    write(dir / "other.csv", "id,y\nq0,1\nq1,2\n");
    const std::string out = (dir / "out").string();
    std::string err;
    CHECK(gsa({"--design", (dir / "folder").string(), "--responses", (dir / "r.csv").string(), "-o",
               out},
              err) == 2);
    CHECK(err.find("folder: is a directory, not a design CSV file") != std::string::npos);
    CHECK(gsa({"--design", (dir / "nope.csv").string(), "--responses", (dir / "r.csv").string(),
               "-o", out},
              err) == 2);
    CHECK(err.find("nope.csv: no such design file") != std::string::npos);
    CHECK(gsa({"--design", (dir / "d.csv").string(), "--responses", (dir / "other.csv").string(),
               "-o", out},
              err) == 2);
    CHECK(err.find("no design run has a response") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "out" / "gsa.csv"));
    CHECK(gsa({"--design", (dir / "d.csv").string(), "--responses", (dir / "r.csv").string(),
               "--bootstrap", "0", "-o", out},
              err) == 0);
    CHECK(fs::exists(dir / "out" / "gsa.csv"));
}

TEST_CASE("study gsa: a bad option is a usage error pointing at the command's help", "[gsa]") {
    // The shared option wrapper (engine/text/options.hpp): the same words as every command.
    std::string err;
    CHECK(gsa({"--nope"}, err) == 2);
    CHECK(err == "study gsa: unrecognised option '--nope' (see 'study gsa --help')\n");
    CHECK(gsa({"--levels", "four"}, err) == 2);
    CHECK(err.find("'--levels' is invalid (see 'study gsa --help')") != std::string::npos);
    CHECK(gsa({"--design"}, err) == 2);
    CHECK(err.find("(see 'study gsa --help')") != std::string::npos);
    CHECK(gsa({}, err) == 2);
    CHECK(err == "study gsa: needs --design and --responses (see 'study gsa --help')\n");
}
