// Results folders (study/exec/store.hpp) and the runner's small parsers: CSV quoting round trips,
// run states read from disk (a partial run.h5 is not done, a held lock is running), claims exclude
// each other, index.csv reads back, foreign folders are refused, --shard is validated.

#include "study/exec/store.hpp"

#include "engine/core/errors.hpp"
#include "engine/text/csv.hpp"
#include "study/exec/session.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

using namespace gs::study;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {

const std::string data = std::string(GS_SOURCE_DIR) + "/tests/data/sweeps/";

/// An empty scratch folder for one test case.
std::string scratch(const std::string& name) {
    const fs::path p =
        fs::path(GS_BINARY_DIR) / "unit-scratch" / (name + "-" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p.parent_path());
    return p.string();
}

} // namespace

TEST_CASE("study: CSV fields are quoted when needed and read back", "[study]") {
    const std::vector<std::string> row = {"plain", "a,b", "say \"hi\"", "two\nlines", ""};
    CHECK(gs::text::csv_row(row) == "plain,\"a,b\",\"say \"\"hi\"\"\",\"two\nlines\",\n");
    const auto rows =
        gs::text::parse_csv("h1,h2\r\n" + gs::text::csv_row(row) + gs::text::csv_row({"x", "y"}));
    REQUIRE(rows.size() == 3);
    CHECK(rows[1] == row);
    CHECK(rows[2] == std::vector<std::string>{"x", "y"});
    CHECK_THROWS(gs::text::parse_csv("\"open"));
}

TEST_CASE("study: run states come from the files, claims exclude each other", "[study]") {
    const Sweep sw = load_sweep(data + "tiny.yaml");
    const std::vector<RunSpec> runs = expand(sw);
    const ResultsDir dir(scratch("states"));
    dir.check_owner(sw, "here"); // a missing folder is fine
    dir.adopt(sw, "here");
    CHECK(owner_name(dir.root()) == "tiny");
    const std::string id = runs[0].id;
    CHECK(dir.probe(id).state == RunState::pending);

    {
        std::optional<FileLock> claim = dir.claim(id);
        REQUIRE(claim);
        CHECK_FALSE(dir.claim(id)); // a second claim, even from this process, fails
        CHECK(dir.probe(id).state == RunState::running);
        CHECK(dir.probe(id, false).state == RunState::pending);
    }
    CHECK(dir.claim(id)); // released with the first claim

    std::ofstream(dir.run_file(id)) << "not an HDF5 file"; // partial or foreign: not a result
    CHECK(dir.probe(id).state == RunState::pending);

    dir.write_failure(id, "guard stop, \"overlap\"\nsecond line", 1.5);
    const RunRecord failed = dir.probe(id);
    CHECK(failed.state == RunState::failed);
    CHECK(failed.error == "guard stop, \"overlap\"\nsecond line");
    CHECK(failed.wall_seconds == 1.5);
    CHECK(dir.failure_time(id) > 0);

    std::vector<RunRecord> records(runs.size());
    records[0] = failed;
    dir.write_index(sw, runs, records);
    const Index idx = read_index(dir.root());
    CHECK(idx.keys == std::vector<std::string>{"material.gamma_n"});
    REQUIRE(idx.rows.size() == runs.size());
    CHECK(idx.rows[0].id == id);
    CHECK(idx.rows[0].record.state == RunState::failed);
    CHECK(idx.rows[0].record.error == failed.error);
    CHECK(idx.rows[0].seed == std::to_string(runs[0].seed));
    CHECK(idx.rows[1].record.state == RunState::pending);
    CHECK(idx.rows[5].params[0] == "10000");

    dir.clear_failure(id);
    CHECK(dir.probe(id).state == RunState::pending);
}

TEST_CASE("study: an output folder of another sweep, or of no sweep, is refused", "[study]") {
    const Sweep sw = load_sweep(data + "tiny.yaml");
    Sweep other = sw;
    other.name = "other";
    const ResultsDir dir(scratch("owner"));
    dir.adopt(sw, "here");
    CHECK_THROWS_WITH(dir.check_owner(other, "x.yaml:3: key 'output'"),
                      Contains("x.yaml:3: key 'output': output folder '" + dir.root() +
                               "' belongs to the sweep 'tiny'"));
    CHECK_THROWS_AS(dir.adopt(other, "here"), gs::InputError);
    CHECK(owner_name(dir.root()) == "tiny"); // untouched

    const ResultsDir plain(scratch("plain"));
    fs::create_directories(plain.root());
    std::ofstream(plain.root() + "/run.h5") << "x";
    CHECK_THROWS_WITH(plain.check_owner(sw, "--out p"),
                      Contains("is not empty and has no sweep.yaml"));
}

TEST_CASE("study: --shard takes K/N with 0 <= K < N", "[study]") {
    int k = -1, n = -1;
    parse_shard("2/5", k, n);
    CHECK(k == 2);
    CHECK(n == 5);
    for (const char* bad : {"5/5", "1", "a/b", "-1/2", "1/0", "1/2/3", ""})
        CHECK_THROWS_WITH(parse_shard(bad, k, n), Contains("--shard: expected K/N"));
    CHECK(available_cores() >= 1);
}

TEST_CASE("study: the run queue hands out fresh runs in order, held ones only later") {
    gs::study::RunQueue q({3, 1, 2});
    CHECK(*q.next() == 3);
    q.retry_later(3); // held by another runner: not before a second has passed
    q.put_back(7);    // a stopped worker's run goes first
    CHECK(*q.next() == 7);
    CHECK(*q.next() == 1);
    CHECK(*q.next() == 2);
    CHECK_FALSE(q.next().has_value());
    CHECK_FALSE(q.empty()); // run 3 is still to be retried
}
