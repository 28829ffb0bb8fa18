// Test helper for the study runner's command-line tests (tests/study/*.sh):
//   check_runs compare A B     every run of A/index.csv is in B with the same seed and state, and
//                              the datasets of done runs (/fields, /observables, /particles,
//                              /parameters/scene) are bit-identical
//   check_runs provenance DIR  each done run's file names its sweep, id, replica, seed and
//                              parameters as index.csv does, and its stored scene hashes to its id
//   check_runs files DIR [--allow-tmp]
//                              DIR exists and holds at least one complete run.h5, and no run.h5
//                              lacks the completion marker, every complete run with frames or a
//                              field has its XDMF sidecar pair (run.xdmf, run.xdmf.h5), and no
//                              partial file (*.tmp: run file or sidecar) is left
//   check_runs attr FILE NAME  prints the /provenance attribute NAME of a run file
// Exit 0 when the check holds, 1 otherwise (with the reason on stderr).

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/version.hpp"
#include "engine/io/h5file.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "study/exec/store.hpp"
#include "study/sweep/sweep.hpp"

namespace fs = std::filesystem;
using gs::engine::io::RunFileReader;
using namespace gs::study;

namespace {

int failures = 0;

void fail(const std::string& what) {
    std::fprintf(stderr, "check_runs: %s\n", what.c_str());
    ++failures;
}

/// Datasets below `group`, recursively (a member that lists is a group).
void datasets(const RunFileReader& r, const std::string& group, std::vector<std::string>& out) {
    if (!r.has(group)) return;
    for (const std::string& m : r.list(group)) {
        const std::string path = group + "/" + m;
        try {
            r.list(path);
            datasets(r, path, out);
        } catch (const std::exception&) {
            out.push_back(path);
        }
    }
}

int compare(const std::string& a, const std::string& b) {
    const Index ia = read_index(a), ib = read_index(b);
    if (ia.rows.size() != ib.rows.size())
        fail("different numbers of runs: " + std::to_string(ia.rows.size()) + " and " +
             std::to_string(ib.rows.size()));
    std::size_t runs = 0, compared = 0;
    for (std::size_t i = 0; i < ia.rows.size() && i < ib.rows.size(); ++i) {
        const IndexRow &ra = ia.rows[i], &rb = ib.rows[i];
        if (ra.id != rb.id || ra.seed != rb.seed || ra.record.state != rb.record.state) {
            fail("row " + std::to_string(i) + " differs: " + ra.id + " " + ra.seed + " vs " +
                 rb.id + " " + rb.seed);
            continue;
        }
        if (ra.record.state != RunState::done) continue;
        const RunFileReader fa(ResultsDir(a).run_file(ra.id)), fb(ResultsDir(b).run_file(rb.id));
        if (fa.read_string("/parameters/scene") != fb.read_string("/parameters/scene"))
            fail(ra.id + ": /parameters/scene differs");
        std::vector<std::string> da, db;
        for (const char* g : {"/fields", "/observables", "/particles"}) {
            datasets(fa, g, da);
            datasets(fb, g, db);
        }
        if (da != db) fail(ra.id + ": different datasets");
        for (const std::string& d : da) {
            std::vector<std::size_t> sa, sb;
            const std::vector<double> va = fa.read_doubles(d, &sa), vb = fb.read_doubles(d, &sb);
            if (sa != sb || va.size() != vb.size() ||
                std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)) != 0)
                fail(ra.id + ": " + d + " differs");
            ++compared;
        }
        ++runs;
    }
    std::printf("compared %zu done runs, %zu datasets: %s\n", runs, compared,
                failures == 0 ? "bit-identical" : "DIFFERENT");
    return failures == 0 ? 0 : 1;
}

int provenance(const std::string& dir) {
    const Index idx = read_index(dir);
    const std::string owner = owner_name(dir);
    std::size_t checked = 0;
    for (const IndexRow& row : idx.rows) {
        if (row.record.state != RunState::done) continue;
        const RunFileReader f(ResultsDir(dir).run_file(row.id));
        auto attr = [&](const char* name) { return f.attr_string("/provenance", name); };
        if (attr("run_id") != row.id) fail(row.id + ": provenance run_id " + attr("run_id"));
        if (attr("sweep") != owner) fail(row.id + ": provenance sweep " + attr("sweep"));
        if (attr("replica") != row.replica) fail(row.id + ": provenance replica");
        if (std::to_string(f.attr_int("/provenance", "seed")) != row.seed)
            fail(row.id + ": provenance seed");
        for (const char* a : {"sweep_file", "master_seed", "executor", "rank", "parameters",
                              "git_revision", "compiler", "host", "start_time", "end_time"})
            if (!f.has_attr("/provenance", a) || attr(a).empty())
                fail(row.id + ": provenance lacks " + a);
        for (std::size_t k = 0; k < idx.keys.size(); ++k)
            if (attr("parameters").find(idx.keys[k] + ": " + row.params[k]) == std::string::npos)
                fail(row.id + ": provenance parameters '" + attr("parameters") + "' lack " +
                     idx.keys[k]);
        // The stored text is the readable form (shortest decimals); the id hashes the canonical
        // form of the scene it parses to.
        const std::string stored = gs::engine::to_canonical_yaml(
            gs::engine::parse_scene(f.read_string("/parameters/scene"), row.id));
        if (run_id(stored, gs::engine::build::model_version) != row.id)
            fail(row.id + ": the stored scene does not hash to the run id");
        if (f.attr_string("/provenance", "status") != "complete")
            fail(row.id + ": status is not complete");
        ++checked;
    }
    std::printf("provenance of %zu done runs: %s\n", checked, failures == 0 ? "ok" : "BAD");
    return failures == 0 ? 0 : 1;
}

int files(const std::string& dir, bool allow_tmp) {
    // A folder that is missing, or holds no complete run, is a failure: the callers check folders
    // where runs were computed, and "no bad file" must not pass on an empty or misspelt folder.
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
        fail("no such folder: " + dir);
        return 1;
    }
    std::size_t complete = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (name.ends_with(".tmp") && !allow_tmp) fail("partial file left: " + e.path().string());
        if (name != "run.h5") continue;
        try {
            const RunFileReader r(e.path().string());
            if (!r.has_attr("/provenance", "complete")) {
                fail("run.h5 without completion marker: " + e.path().string());
                continue;
            }
            ++complete;
            // The engine puts the sidecar in place before the run file's rename, so a complete
            // run file without it means a kill or a failure cut the sidecar short.
            const bool viewable =
                r.has("/particles/grains/position/value") || r.has("/fields/displacement/ux");
            const fs::path d = e.path().parent_path();
            if (viewable && !(fs::is_regular_file(d / "run.xdmf", ec) &&
                              fs::is_regular_file(d / "run.xdmf.h5", ec)))
                fail("complete run.h5 without its XDMF sidecar pair: " + e.path().string());
        } catch (const std::exception& ex) {
            fail("unreadable run.h5: " + std::string(ex.what()));
        }
    }
    if (ec) fail("cannot list " + dir + ": " + ec.message());
    if (complete == 0) fail("no complete run file below " + dir);
    std::printf("%zu complete run files, %s\n", complete,
                failures == 0 ? "no partial files" : "BAD");
    return failures == 0 ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    try {
        const std::string cmd = argc > 1 ? argv[1] : "";
        if (cmd == "compare" && argc == 4) return compare(argv[2], argv[3]);
        if (cmd == "provenance" && argc == 3) return provenance(argv[2]);
        if (cmd == "files" && (argc == 3 || (argc == 4 && std::string(argv[3]) == "--allow-tmp")))
            return files(argv[2], argc == 4);
        if (cmd == "attr" && argc == 4) {
            std::printf("%s\n", RunFileReader(argv[2]).attr_string("/provenance", argv[3]).c_str());
            return 0;
        }
        std::fprintf(stderr,
                     "usage: check_runs compare A B | provenance DIR | files DIR [--allow-tmp] | "
                     "attr FILE NAME\n");
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "check_runs: %s\n", e.what());
        return 1;
    }
}
