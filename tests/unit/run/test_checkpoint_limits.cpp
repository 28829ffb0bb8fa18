// A checkpoint whose checksum is right but whose contents are not (engine/io/checkpoint.hpp,
// CheckpointLimits): every entry of a real checkpoint is covered by a limit; an out-of-range
// neighbour index, particle id, pair key, flag, field size, block count or frame count, written
// with a recomputed (valid) checksum, is refused with a warning naming the file and the entry, and
// the run starts over and ends equal to the uninterrupted run (nothing of it is used, nothing
// computed is lost). And the checkpoint's file type and size: a directory, a FIFO, a link to
// /dev/zero are refused with an InputError naming the path (nothing blocks or reads without end);
// a sparse file beyond checkpoint_size_limit() is refused before a byte of it is read; a link to a
// valid checkpoint resumes; a dangling link is no checkpoint.
#include "../analysis/capture.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/version.hpp"
#include "engine/io/checkpoint.hpp"
#include "engine/io/h5file.hpp"
#include "engine/run/simulation.hpp"
#include "engine/scene/scene_yaml.hpp"

#include <catch2/catch.hpp>

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

using namespace gs::engine;
namespace fs = std::filesystem;

namespace {

// A scratch folder for this file's tests (the shared helper of tests/unit/analysis/capture.hpp).
struct Scratch : gs::analysis::test::ScratchDir {
    Scratch()
        : ScratchDir("gs_ckptlim") {}
};

/// tests/data/sweeps/tiny_scene.yaml (150 grains, 58 wall particles) with 1 + 3 cycles, field
/// blocks of one cycle, frames every cycle and a checkpoint every 2 cycles: the checkpoint after
/// cycle 2 holds a block mean, a frame, ledger rows and (Cundall-Strack) a contact history.
Scene scene(bool cundall_strack) {
    Scene s = load_scene(std::string(GS_SOURCE_DIR) + "/tests/data/sweeps/tiny_scene.yaml");
    s.schedule.transient_cycles = 1;
    s.schedule.averaged_cycles = 3;
    s.output.block_cycles = 1;
    s.output.snapshot_every = 1;
    s.schedule.checkpoint_every = 2;
    if (cundall_strack) s.material.tangential = TangentialLaw::cundall_strack;
    return s;
}

RunSummary run(const Scene& s, const std::string& out, long stop_after = 0,
               std::vector<std::string>* warnings = nullptr) {
    RunOptions o;
    o.out_file = out;
    o.stop_after_cycles = stop_after;
    o.warn = [warnings](const std::string& w) {
        if (warnings) warnings->push_back(w);
    };
    return run_scene(s, o);
}

io::CheckpointId id_of(const Scene& s) {
    const std::string text = to_canonical_yaml(s);
    return {build::model_version, io::fnv1a64(text.data(), text.size())};
}

/// One entry of a payload, parsed with the layout of checkpoint.hpp (u16 name length, name, u32
/// element size, u64 count, bytes): the test edits entries and writes the payload back.
struct Entry {
    std::string name;
    std::uint32_t size = 0;
    std::uint64_t count = 0;
    std::string bytes;
};

std::vector<Entry> parse(const std::string& p) {
    std::vector<Entry> out;
    std::size_t at = 0;
    while (at < p.size()) {
        Entry e;
        std::uint16_t len = 0;
        std::memcpy(&len, p.data() + at, 2);
        e.name = p.substr(at + 2, len);
        at += 2 + len;
        std::memcpy(&e.size, p.data() + at, 4);
        std::memcpy(&e.count, p.data() + at + 4, 8);
        at += 12;
        e.bytes = p.substr(at, e.size * e.count);
        at += e.bytes.size();
        out.push_back(std::move(e));
    }
    REQUIRE(at == p.size());
    return out;
}

std::string serialise(const std::vector<Entry>& es) {
    std::string p;
    for (const Entry& e : es) {
        const auto len = static_cast<std::uint16_t>(e.name.size());
        p.append(reinterpret_cast<const char*>(&len), 2);
        p += e.name;
        p.append(reinterpret_cast<const char*>(&e.size), 4);
        p.append(reinterpret_cast<const char*>(&e.count), 8);
        p += e.bytes;
    }
    return p;
}

Entry& find(std::vector<Entry>& es, const std::string& name) {
    for (Entry& e : es)
        if (e.name == name) return e;
    FAIL("no entry " << name);
    throw std::logic_error("unreachable");
}

template <class T>
void set(Entry& e, std::size_t k, T v) {
    REQUIRE(e.size == sizeof v);
    REQUIRE(k < e.count);
    std::memcpy(e.bytes.data() + k * sizeof v, &v, sizeof v);
}

template <class T>
T get(const Entry& e, std::size_t k) {
    T v;
    std::memcpy(&v, e.bytes.data() + k * sizeof v, sizeof v);
    return v;
}

void drop_last(Entry& e) {
    REQUIRE(e.count > 0);
    --e.count;
    e.bytes.resize(e.bytes.size() - e.size);
}

bool same_file_bits(const std::string& a, const std::string& b) {
    // The run files outside /provenance: the datasets that a resumed or restarted run recomputes.
    const io::RunFileReader ra(a), rb(b);
    long compared = 0;
    std::function<void(const std::string&)> walk = [&](const std::string& g) {
        const auto names = ra.list(g);
        REQUIRE(names == rb.list(g));
        for (const std::string& n : names) {
            const std::string p = (g == "/" ? "/" : g + "/") + n;
            if (p == "/provenance") continue;
            if (ra.is_group(p)) {
                walk(p);
                continue;
            }
            INFO(p);
            if (ra.info(p).kind == 's')
                CHECK(ra.read_string(p) == rb.read_string(p));
            else {
                const auto va = ra.read_doubles(p), vb = rb.read_doubles(p); // bits: NaN too
                CHECK((va.size() == vb.size() &&
                       (va.empty() ||
                        std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)) == 0)));
            }
            ++compared;
        }
    };
    walk("/");
    return compared > 20;
}

} // namespace

TEST_CASE("every entry of a run's checkpoint is covered by a limit", "[checkpoint]") {
    // A member added to a checkpointed object, or an entry renamed, must get its limit in
    // run_checkpoint_limits (engine/io/checkpoint.cpp): this names the entry that has none.
    for (const bool cs : {false, true}) {
        for (const bool gear6 : {false, true}) {
            Scratch dir;
            Scene s = scene(cs);
            if (gear6) {
                s.integrator.kind = IntegratorKind::gear6;
                s.integrator.dt = 1.0e-5;
            }
            const std::string out = dir.file("run.h5");
            REQUIRE(run(s, out, 2).stopped);
            const auto c = io::read_checkpoint(io::checkpoint_path(out), id_of(s));
            REQUIRE(c);
            const io::CheckpointLimits limits = io::run_checkpoint_limits({});
            const auto entries = parse(c->payload);
            CHECK(entries.size() > 80);
            for (const Entry& e : entries) {
                INFO("entry " << e.name << (cs ? ", Cundall-Strack" : ", Haff-Werner")
                              << (gear6 ? ", Gear-6" : ", Verlet"));
                CHECK(limits.covers(e.name));
            }
        }
    }
}

TEST_CASE("the limits accept every checkpoint a run writes", "[checkpoint]") {
    // A refusal of a sound checkpoint would silently recompute the run from the start: without
    // friction (no angular columns), with springs on a flat bottom (plane lists and histories),
    // with Gear-6, each stopped at its checkpoint resumes from it without a warning.
    struct Kind {
        const char* what;
        TangentialLaw law;
        bool gear6, flat;
    };
    for (const Kind& k :
         {Kind{"no friction, Verlet", TangentialLaw::none, false, false},
          Kind{"no friction, Gear-6", TangentialLaw::none, true, false},
          Kind{"Cundall-Strack, flat bottom, Gear-6", TangentialLaw::cundall_strack, true, true},
          Kind{"Haff-Werner, flat bottom", TangentialLaw::haff_werner, false, true}}) {
        INFO(k.what);
        Scratch dir;
        Scene s = scene(false);
        s.material.tangential = k.law;
        if (k.gear6) {
            s.integrator.kind = IntegratorKind::gear6;
            s.integrator.dt = 1.0e-5;
        }
        if (k.flat) s.container.bottom = BottomKind::flat;
        const std::string out = dir.file("run.h5");
        REQUIRE(run(s, out, 2).stopped);
        std::vector<std::string> warnings;
        const RunSummary r = run(s, out, 0, &warnings);
        CHECK(warnings.empty());
        CHECK(r.resumed_at == 2);
    }
}

TEST_CASE("a checkpoint with a valid checksum but out-of-range contents is refused, the run "
          "starts over",
          "[checkpoint]") {
    Scratch dir;
    const Scene s = scene(true);
    const std::string ref = dir.file("ref.h5");
    REQUIRE_FALSE(run(s, ref).stopped);
    const std::string out = dir.file("run.h5");
    const std::string ckpt = io::checkpoint_path(out);
    REQUIRE(run(s, out, 2).stopped);
    const auto good = io::read_checkpoint(ckpt, id_of(s));
    REQUIRE(good);
    std::vector<Entry> entries = parse(good->payload);
    // The tiny scene's 208 particles, 150 of them grains (the limits' ranges below).
    REQUIRE(find(entries, "p.x").count == 208);
    REQUIRE(find(entries, "nl.x0").count == 150);

    struct Case {
        const char* entry;
        const char* reason;
        std::function<void(std::vector<Entry>&)> edit;
    };
    const std::vector<Case> cases = {
        {"nl.gg.j", "outside [0, 149]",
         [](auto& es) { set<std::int32_t>(find(es, "nl.gg.j"), 0, 100000); }},
        {"nl.gg.i", "outside [0, 149]",
         [](auto& es) { set<std::int32_t>(find(es, "nl.gg.i"), 3, -1); }},
        {"nl.gw.j", "outside [150, 207]",
         [](auto& es) { set<std::int32_t>(find(es, "nl.gw.j"), 0, 7); }},
        {"nl.over", "outside [0, 207]",
         [](auto& es) {
             Entry& e = find(es, "nl.over");
             if (e.count == 0) { // make room for one
                 e.count = 1;
                 e.bytes.assign(4, '\0');
             }
             set<std::int32_t>(e, 0, 1 << 30);
         }},
        {"nl.gg.rsum", "expected the", [](auto& es) { drop_last(find(es, "nl.gg.rsum")); }},
        {"nl.hist.gg.key", "not both below 208",
         [](auto& es) {
             set<std::uint64_t>(find(es, "nl.hist.gg.key"), 0, std::uint64_t{5000} << 32);
         }},
        {"nl.hist.gg.zeta", "expected the",
         [](auto& es) { drop_last(find(es, "nl.hist.gg.zeta")); }},
        {"nl.hist.enabled", "differs from this run's set-up",
         [](auto& es) { set<bool>(find(es, "nl.hist.enabled"), 0, false); }},
        {"p.id", "outside [0, 207]",
         [](auto& es) { set<std::int32_t>(find(es, "p.id"), 10, 208); }},
        {"p.vx", "207 elements, expected 208", [](auto& es) { drop_last(find(es, "p.vx")); }},
        {"verlet.ax", "149 elements, expected 150",
         [](auto& es) { drop_last(find(es, "verlet.ax")); }},
        {"sys.overlap_flag", "neither 0 nor 1",
         [](auto& es) { find(es, "sys.overlap_flag").bytes[0] = 7; }},
        {"sys.drive", "neither 0 nor 1", [](auto& es) { find(es, "sys.drive").bytes[24] = 2; }},
        {"field.nx", "differs from this run's set-up",
         [](auto& es) { set<std::int32_t>(find(es, "field.nx"), 0, 1000); }},
        {"field.sx", "elements, expected 300", [](auto& es) { drop_last(find(es, "field.sx")); }},
        {"field.in_block", "outside",
         [](auto& es) { set<long>(find(es, "field.in_block"), 0, 99); }},
        {"field.blocks_done", "blocks, but 'field.blk_fx' holds",
         [](auto& es) { set<long>(find(es, "field.blocks_done"), 0, 0); }},
        {"field.blocks_done", "outside",
         [](auto& es) { set<long>(find(es, "field.blocks_done"), 0, 1L << 40); }},
        {"frames.time", "frames, but 'frames.omega' holds",
         [](auto& es) { drop_last(find(es, "frames.omega")); }},
        {"ledger.res", "expected the", [](auto& es) { drop_last(find(es, "ledger.res")); }},
        {"run.cycles_done", "outside [1, 3]",
         [](auto& es) { set<long>(find(es, "run.cycles_done"), 0, 4); }},
    };
    // The first case runs to the end: its result is the uninterrupted run's, bit for bit; the
    // others stop after one cycle, having started over (never resumed from the bad file).
    bool full = true;
    for (const Case& c : cases) {
        INFO(c.entry << ": " << c.reason);
        std::vector<Entry> es = entries;
        c.edit(es);
        io::write_checkpoint(ckpt, good->id, good->cycles, serialise(es)); // a valid checksum
        std::vector<std::string> warnings;
        const RunSummary r = run(s, out, full ? 0 : 1, &warnings);
        REQUIRE(warnings.size() == 1);
        CHECK_THAT(warnings[0], Catch::Contains(ckpt));
        CHECK_THAT(warnings[0], Catch::Contains(std::string("entry '") + c.entry + "'"));
        CHECK_THAT(warnings[0], Catch::Contains(c.reason));
        CHECK_THAT(warnings[0], Catch::Contains("the run starts over"));
        CHECK(r.resumed_at == -1);
        if (full) {
            CHECK_FALSE(fs::exists(ckpt));
            CHECK(same_file_bits(ref, out));
            fs::remove(out);
        } else {
            CHECK(r.stopped);
        }
        full = false;
    }
    // The untouched payload still resumes (the limits refuse nothing a run writes).
    io::write_checkpoint(ckpt, good->id, good->cycles, good->payload);
    std::vector<std::string> warnings;
    const RunSummary r = run(s, out, 0, &warnings);
    CHECK(warnings.empty());
    CHECK(r.resumed_at == 2);
    CHECK(same_file_bits(ref, out));
}

TEST_CASE("StateReader applies its limits before copying and names the entry", "[checkpoint]") {
    io::StateWriter w;
    std::vector<std::int32_t> idx = {0, 5, 9};
    std::vector<double> col = {1, 2};
    w("a.idx", idx);
    w("a.col", col);
    io::CheckpointLimits lim;
    lim.add("a.idx", [](const io::EntryView& e, const io::StateReader&) {
        for (std::size_t k = 0; k < e.count; ++k) {
            std::int32_t v;
            std::memcpy(&v, e.data + 4 * k, 4);
            if (v >= 8) return std::string("index ") + std::to_string(v) + " >= 8";
        }
        return std::string();
    });
    {
        io::StateReader r(w.bytes(), &lim);
        std::vector<std::int32_t> got = {42};
        CHECK_THROWS_AS(r("a.idx", got), io::CheckpointCorrupt);
        CHECK(got == std::vector<std::int32_t>{42}); // nothing copied
    }
    {
        io::StateReader r(w.bytes(), &lim);
        std::vector<std::int32_t> got;
        CHECK_THROWS_WITH(r("a.idx", got),
                          Catch::Contains("entry 'a.idx'") && Catch::Contains("index 9 >= 8"));
    }
    {
        io::CheckpointLimits open;
        open.add("a.*", [](const io::EntryView&, const io::StateReader& r) {
            return r.count_of("a.idx").value_or(0) == 3 || !r.count_of("a.idx") ? std::string()
                                                                                : "no";
        });
        io::StateReader r(w.bytes(), &open);
        std::vector<std::int32_t> a;
        std::vector<double> b;
        r("a.idx", a);
        r("a.col", b);
        r.finish();
        CHECK(r.unchecked().empty());
        CHECK(r.count_of("a.col") == 2u);
        CHECK_FALSE(r.count_of("a.none"));
    }
}

TEST_CASE("a checkpoint path that is not a regular file is refused naming it", "[checkpoint]") {
    Scratch dir;
    const Scene s = scene(false);
    const std::string out = dir.file("run.h5");
    const std::string ckpt = io::checkpoint_path(out);
    const io::CheckpointId id = id_of(s);
    auto refused = [&](const std::string& what) {
        try {
            io::read_checkpoint(ckpt, id);
            FAIL("read");
        } catch (const gs::InputError& e) {
            CHECK_THAT(e.what(), Catch::Contains(ckpt) && Catch::Contains(what) &&
                                     Catch::Contains("not a regular file"));
        }
    };
    SECTION("a directory") {
        fs::create_directory(ckpt);
        refused("a directory");
        // And the whole run: refused before anything is computed, the folder left alone.
        CHECK_THROWS_AS(run(s, out), gs::InputError);
        CHECK(fs::is_directory(ckpt));
        CHECK_FALSE(fs::exists(out));
    }
    SECTION("a FIFO (would block a plain open)") {
        REQUIRE(::mkfifo(ckpt.c_str(), 0644) == 0);
        refused("a FIFO");
    }
    SECTION("a link to /dev/zero (would read without end)") {
        fs::create_symlink("/dev/zero", ckpt);
        refused("a character device");
    }
    SECTION("a FIFO at the tmp path fails the write at once") {
        REQUIRE(::mkfifo((ckpt + ".tmp").c_str(), 0644) == 0);
        CHECK_THROWS_WITH(io::write_checkpoint(ckpt, id, 1, "x"),
                          Catch::Contains("cannot write checkpoint " + ckpt + ".tmp"));
        CHECK_FALSE(fs::exists(ckpt));
    }
    SECTION("a dangling link is no checkpoint") {
        fs::create_symlink(dir.file("nowhere"), ckpt);
        CHECK_FALSE(io::read_checkpoint(ckpt, id));
    }
    SECTION("a link to a valid checkpoint is read") {
        REQUIRE(run(s, out, 2).stopped);
        fs::rename(ckpt, dir.file("real.ckpt"));
        fs::create_symlink(dir.file("real.ckpt"), ckpt);
        const auto c = io::read_checkpoint(ckpt, id);
        REQUIRE(c);
        CHECK(c->cycles == 2);
    }
    SECTION("a file larger than the size limit is refused before it is read") {
        // Sparse: no disk space, and reading it would need more memory than the limit allows.
        const std::uint64_t limit = io::checkpoint_size_limit();
        CHECK(limit >= (std::uint64_t{64} << 20));
        { std::ofstream(ckpt, std::ios::binary) << "GSCKPT01"; }
        fs::resize_file(ckpt, limit + 1);
        CHECK_THROWS_WITH(io::read_checkpoint(ckpt, id),
                          Catch::Contains(std::to_string(limit + 1) + " bytes, more than the " +
                                          std::to_string(limit)));
    }
}
