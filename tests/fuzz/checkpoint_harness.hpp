// The fuzz harness of the checkpoint reader (engine/io/checkpoint.hpp; target fuzz_checkpoint,
// .ci/fuzz; docs/validation.md#fuzzing), apart from harness.hpp so that it needs nothing but
// engine/io/checkpoint.cpp. A checkpoint's checksum makes raw bytes useless beyond the header, so
// the input mostly describes a checkpoint instead: the run's shape (grains, wall particles, field
// grid, flags), a consistent state of that shape, then edits of its entries (an element set to a
// boundary value, an entry cut or lengthened, a byte of a flag or struct changed, a count or an
// element size or a name altered); the result is written with a valid checksum and read back with
// read_checkpoint and a StateReader under run_checkpoint_limits, in the entries, order and element
// sizes of engine/run/simulation.cpp's run_state (tests/unit/fuzz/test_fuzz_checkpoint.cpp
// compares them with real checkpoints). The reader may refuse (CheckpointCorrupt, InputError); a
// checkpoint it accepts is then used as the engine uses one, every index and count through at():
// an accepted checkpoint that indexes out of its arrays is a finding. With the first byte's top
// bit set, the rest of the input is the checkpoint file itself (the header checks).
#pragma once

#include <unistd.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/io/checkpoint.hpp"

namespace gs::fuzz::ckpt {

namespace io = engine::io;

[[noreturn]] inline void finding(const std::string& what) {
    std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
    std::abort();
}

/// A struct member of the engine's state, by size only (its fields are doubles and, for Drive, a
/// flag at byte 24).
template <std::size_t N>
struct Blob {
    unsigned char b[N];
};

/// The shape the limits are derived from (io::RunCheckpointShape) and the integrator.
struct Shape {
    std::size_t ng = 1, nw = 0;
    int nx = 1, ny = 1, block_intervals = 1;
    long cycles = 2, max_intervals = 0;
    bool history = false, rotation = true, gear6 = false;
    std::size_t n() const { return ng + nw; }
    io::RunCheckpointShape limits_shape() const {
        return {n(), ng, rotation, history, cycles, nx, ny, block_intervals, max_intervals};
    }
};

struct PairCols {
    std::vector<std::int32_t> i, j;
    std::vector<double> rsum;
    std::vector<Blob<32>> c;
};
struct PlaneCols {
    std::vector<std::int32_t> i;
    std::vector<Blob<32>> c;
};
struct HistCols {
    std::vector<double> zeta;
    std::vector<Blob<16>> c;
    std::vector<std::uint64_t> key;
};

/// The run's state as a checkpoint holds it, in the element types of the engine's members.
struct State {
    long cycles_done = 1, s0 = 0;
    double wall_before = 0;
    std::vector<char> start;
    Blob<24> settle{};
    std::array<std::vector<double>, 14> p; // x y vx vy omega phi fx fy tau radius mass inv_mass
                                           // inv_inertia wall_x0
    std::vector<std::int32_t> id;
    Blob<32> drive{};
    double dt = 1e-5;
    long step = 0;
    double t_offset = 0;
    Blob<40> rates{};
    Blob<32> ledger{};
    bool overlap = false;
    std::vector<double> x0, y0;
    std::vector<std::int32_t> over;
    PairCols gg, gw;
    PlaneCols left, right, floor;
    bool hist_on = false, stale = false;
    std::array<HistCols, 5> hist; // gg gw left right floor
    long builds = 1;
    std::int32_t verdict = -1;
    std::array<std::array<std::vector<double>, 5>, 3> gear6; // x y p, r_1 .. r_5
    std::array<std::vector<double>, 3> verlet;               // ax ay al
    bool tripped = false;
    double width = 30, height = 40, cell = 2;
    std::int32_t nx = 1, ny = 1, bi = 1;
    long intervals = 0, snapshots = 0, outside = 0, in_block = 0;
    std::vector<double> px, py;
    std::array<std::vector<double>, 17> cells; // sx sy n mx my area bx by bn mbx mby mbx2 mby2 nb
                                               // mass_sum mass_start mass_now
    std::vector<double> fx, fy, bfx, bfy;
    std::array<std::vector<double>, 5> blk; // fx fy ux uy n
    long blocks_done = 0;
    std::array<std::vector<double>, 9> led; // time kin_t kin_r pot el work dn dt res
    std::vector<double> fr_xy, fr_v, fr_omega, fr_time;
    std::vector<std::int64_t> fr_step;
};

inline constexpr const char* kParticleCols[14] = {
    "p.x",  "p.y",   "p.vx",     "p.vy",   "p.omega",    "p.phi",         "p.fx",
    "p.fy", "p.tau", "p.radius", "p.mass", "p.inv_mass", "p.inv_inertia", "p.wall_x0"};
inline constexpr const char* kCellCols[17] = {
    "field.sx",   "field.sy", "field.n",        "field.mx",         "field.my",      "field.area",
    "field.bx",   "field.by", "field.bn",       "field.mbx",        "field.mby",     "field.mbx2",
    "field.mby2", "field.nb", "field.mass_sum", "field.mass_start", "field.mass_now"};
inline constexpr const char* kLedgerCols[9] = {"ledger.time", "ledger.kin_t", "ledger.kin_r",
                                               "ledger.pot",  "ledger.el",    "ledger.work",
                                               "ledger.dn",   "ledger.dt",    "ledger.res"};

/// run_state's sequence of entries (engine/run/simulation.cpp and the checkpoint_state of the
/// objects it visits), for StateWriter and StateReader alike.
template <class A>
void visit(A& a, State& s, bool gear6) {
    a("run.cycles_done", s.cycles_done);
    a("run.s0", s.s0);
    a("run.wall_before", s.wall_before);
    a("run.start", s.start);
    a("run.settle", s.settle);
    for (int k = 0; k < 14; ++k)
        a(kParticleCols[k], s.p[static_cast<std::size_t>(k)]);
    a("p.id", s.id);
    a("sys.drive", s.drive);
    a("sys.dt", s.dt);
    a("sys.step", s.step);
    a("sys.t_offset", s.t_offset);
    a("sys.rates", s.rates);
    a("sys.ledger", s.ledger);
    a("sys.overlap_flag", s.overlap);
    a("nl.x0", s.x0);
    a("nl.y0", s.y0);
    a("nl.over", s.over);
    for (auto [name, L] : {std::pair{"nl.gg", &s.gg}, std::pair{"nl.gw", &s.gw}}) {
        const std::string n(name);
        a((n + ".i").c_str(), L->i);
        a((n + ".j").c_str(), L->j);
        a((n + ".rsum").c_str(), L->rsum);
        a((n + ".c").c_str(), L->c);
    }
    a("nl.left.i", s.left.i);
    a("nl.left.c", s.left.c);
    a("nl.right.i", s.right.i);
    a("nl.right.c", s.right.c);
    a("nl.floor.i", s.floor.i);
    a("nl.floor.c", s.floor.c);
    a("nl.hist.enabled", s.hist_on);
    a("nl.hist.stale_coeffs", s.stale);
    const char* hn[5] = {"nl.hist.gg", "nl.hist.gw", "nl.hist.left", "nl.hist.right",
                         "nl.hist.floor"};
    for (int h = 0; h < 5; ++h) {
        const std::string n(hn[h]);
        a((n + ".zeta").c_str(), s.hist[static_cast<std::size_t>(h)].zeta);
        a((n + ".c").c_str(), s.hist[static_cast<std::size_t>(h)].c);
        a((n + ".key").c_str(), s.hist[static_cast<std::size_t>(h)].key);
    }
    a("nl.builds", s.builds);
    a("nl.verdict", s.verdict);
    if (gear6) {
        const char* q = "xyp";
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 5; ++k) {
                const std::string n = std::string("gear6.") + q[c] + std::to_string(k + 1);
                a(n.c_str(), s.gear6[static_cast<std::size_t>(c)][static_cast<std::size_t>(k)]);
            }
    } else {
        a("verlet.ax", s.verlet[0]);
        a("verlet.ay", s.verlet[1]);
        a("verlet.al", s.verlet[2]);
    }
    a("engine.tripped", s.tripped);
    a("field.width", s.width);
    a("field.height", s.height);
    a("field.cell", s.cell);
    a("field.nx", s.nx);
    a("field.ny", s.ny);
    a("field.block_intervals", s.bi);
    a("field.intervals", s.intervals);
    a("field.snapshots", s.snapshots);
    a("field.outside", s.outside);
    a("field.in_block", s.in_block);
    a("field.px", s.px);
    a("field.py", s.py);
    for (int k = 0; k < 14; ++k) // sx .. nb
        a(kCellCols[k], s.cells[static_cast<std::size_t>(k)]);
    a("field.fx", s.fx);
    a("field.fy", s.fy);
    a("field.bfx", s.bfx);
    a("field.bfy", s.bfy);
    for (int k = 14; k < 17; ++k) // mass_sum, mass_start, mass_now
        a(kCellCols[k], s.cells[static_cast<std::size_t>(k)]);
    a("field.blk_fx", s.blk[0]);
    a("field.blk_fy", s.blk[1]);
    a("field.blk_ux", s.blk[2]);
    a("field.blk_uy", s.blk[3]);
    a("field.blk_n", s.blk[4]);
    a("field.blocks_done", s.blocks_done);
    for (int k = 0; k < 9; ++k)
        a(kLedgerCols[k], s.led[static_cast<std::size_t>(k)]);
    a("frames.xy", s.fr_xy);
    a("frames.v", s.fr_v);
    a("frames.omega", s.fr_omega);
    a("frames.time", s.fr_time);
    a("frames.step", s.fr_step);
}

/// Reads bytes from the input, zeros after its end.
class Bytes {
  public:
    Bytes(const std::uint8_t* d, std::size_t n)
        : d_(d)
        , n_(n) {}
    std::uint8_t next() { return at_ < n_ ? d_[at_++] : 0; }
    bool more(std::size_t k) const { return at_ + k <= n_; }

  private:
    const std::uint8_t* d_;
    std::size_t n_, at_ = 0;
};

/// A consistent state of the shape the input's first bytes describe.
inline State consistent(Bytes& in, Shape& sh) {
    const std::uint8_t b0 = in.next(), b1 = in.next(), b2 = in.next(), b3 = in.next();
    sh.ng = 1 + b0 % 8;
    sh.nw = b1 % 6;
    sh.nx = 1 + b2 % 4;
    sh.ny = 1 + (b2 / 4) % 4;
    sh.history = b3 & 1;
    sh.rotation = b3 & 2;
    sh.gear6 = b3 & 4;
    sh.block_intervals = 1 + (b3 >> 3) % 3;
    sh.cycles = 2 + b1 / 6 % 5;
    sh.max_intervals = sh.cycles * 2;
    const std::size_t n = sh.n(), ng = sh.ng, nw = sh.nw;
    State s;
    s.cycles_done = 1 + static_cast<long>(b0 / 8) % (sh.cycles - 1);
    s.start.assign(20, '2');
    for (std::size_t k = 0; k < 14; ++k)
        s.p[k].assign(k == 13 ? nw : n, 0.5);
    for (std::size_t k = 0; k < n; ++k)
        s.id.push_back(static_cast<std::int32_t>(n - 1 - k)); // a permutation of 0 .. n-1
    s.drive.b[24] = 1;
    s.x0.assign(ng, 1.0);
    s.y0.assign(ng, 2.0);
    const std::uint8_t lists = in.next();
    for (std::size_t k = 0; k < ng && k < lists % 4u; ++k)
        s.over.push_back(static_cast<std::int32_t>(ng - 1 - k));
    for (std::size_t i = 0; i + 1 < ng && s.gg.i.size() < (lists / 4u) % 6u; ++i) {
        s.gg.i.push_back(static_cast<std::int32_t>(i));
        s.gg.j.push_back(static_cast<std::int32_t>(i + 1));
    }
    for (std::size_t i = 0; nw > 0 && i < ng && s.gw.i.size() < (lists / 32u) % 4u; ++i) {
        s.gw.i.push_back(static_cast<std::int32_t>(i));
        s.gw.j.push_back(static_cast<std::int32_t>(ng + i % nw));
    }
    for (PairCols* L : {&s.gg, &s.gw}) {
        L->rsum.assign(L->i.size(), 2.0);
        L->c.resize(L->i.size());
    }
    const std::uint8_t planes = in.next();
    PlaneCols* P[3] = {&s.left, &s.right, &s.floor};
    for (int q = 0; q < 3; ++q) {
        for (std::size_t i = 0; i < ng && i < (planes >> (2 * q)) % 4u; ++i)
            P[q]->i.push_back(static_cast<std::int32_t>(i));
        P[q]->c.resize(P[q]->i.size());
    }
    s.hist_on = sh.history;
    if (sh.history) {
        const std::vector<std::int32_t>* li[5] = {&s.gg.i, &s.gw.i, &s.left.i, &s.right.i,
                                                  &s.floor.i};
        const std::vector<std::int32_t>* lj[5] = {&s.gg.j, &s.gw.j, nullptr, nullptr, nullptr};
        for (std::size_t h = 0; h < 5; ++h) {
            const std::size_t m = li[h]->size();
            s.hist[h].zeta.assign(m, 0.0);
            s.hist[h].c.resize(m);
            for (std::size_t k = 0; k < m; ++k) {
                const auto a = static_cast<std::uint64_t>((*li[h])[k]);
                const auto b = lj[h] ? static_cast<std::uint64_t>((*lj[h])[k]) : 0;
                s.hist[h].key.push_back(lj[h] ? (std::min(a, b) << 32) | std::max(a, b) : a << 32);
            }
        }
    }
    for (int c = 0; c < 3; ++c)
        for (auto& col : s.gear6[static_cast<std::size_t>(c)])
            col.assign(c == 2 && !sh.rotation ? 0 : ng, 0.0);
    s.verlet[0].assign(ng, 0.0);
    s.verlet[1].assign(ng, 0.0);
    s.verlet[2].assign(sh.rotation ? ng : 0, 0.0);
    s.nx = sh.nx;
    s.ny = sh.ny;
    s.bi = sh.block_intervals;
    const auto cells = static_cast<std::size_t>(sh.nx * sh.ny);
    const auto nfx = static_cast<std::size_t>((sh.nx + 1) * sh.ny);
    const auto nfy = static_cast<std::size_t>(sh.nx * (sh.ny + 1));
    const std::uint8_t f = in.next();
    s.intervals = f % (sh.max_intervals + 1);
    s.snapshots = s.intervals + (s.intervals > 0 || (f & 0x80) ? 1 : 0);
    s.in_block = s.intervals % sh.block_intervals;
    s.blocks_done = s.intervals / sh.block_intervals;
    if (s.snapshots > 0) {
        s.px.assign(ng, 1.0);
        s.py.assign(ng, 1.0);
    }
    for (auto& c : s.cells)
        c.assign(cells, 0.0);
    s.fx.assign(nfx, 0.0);
    s.bfx.assign(nfx, 0.0);
    s.fy.assign(nfy, 0.0);
    s.bfy.assign(nfy, 0.0);
    const auto b = static_cast<std::size_t>(s.blocks_done);
    s.blk[0].assign(b * nfx, 0.0);
    s.blk[1].assign(b * nfy, 0.0);
    for (int k = 2; k < 5; ++k)
        s.blk[static_cast<std::size_t>(k)].assign(b * cells, 0.0);
    const std::uint8_t rows = in.next();
    for (auto& l : s.led)
        l.assign(static_cast<std::size_t>(rows % (sh.cycles + 2)), 1.0);
    const auto frames = static_cast<std::size_t>((rows / 16) % (sh.cycles + 1));
    s.fr_xy.assign(frames * ng * 2, 0.0);
    s.fr_v.assign(frames * ng * 2, 0.0);
    s.fr_omega.assign(frames * ng, 0.0);
    s.fr_time.assign(frames, 0.0);
    s.fr_step.assign(frames, 1);
    return s;
}

/// One entry of a payload (u16 name length, name, u32 element size, u64 count, bytes).
struct Entry {
    std::string name;
    std::uint32_t size = 0;
    std::uint64_t count = 0;
    std::string bytes;
};

inline std::vector<Entry> entries_of(const std::string& payload) {
    std::vector<Entry> out;
    std::size_t at = 0;
    while (at + 2 <= payload.size()) {
        Entry e;
        std::uint16_t len;
        std::memcpy(&len, payload.data() + at, 2);
        e.name = payload.substr(at + 2, len);
        at += 2 + len;
        std::memcpy(&e.size, payload.data() + at, 4);
        std::memcpy(&e.count, payload.data() + at + 4, 8);
        at += 12;
        e.bytes = payload.substr(at, e.size * e.count);
        at += e.bytes.size();
        out.push_back(std::move(e));
    }
    return out;
}

inline std::string payload_of(const std::vector<Entry>& es) {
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

/// Boundary values for an edited integer element.
inline std::int64_t boundary(std::uint8_t b, const Shape& sh) {
    const auto n = static_cast<std::int64_t>(sh.n()), ng = static_cast<std::int64_t>(sh.ng);
    const std::int64_t t[16] = {-1,    0,     1,         ng - 1,   ng,        ng + 1,
                                n - 1, n,     n + 1,     1 << 16,  INT32_MAX, INT32_MIN,
                                -n,    2 * n, INT64_MAX, INT64_MIN};
    return t[b % 16];
}

/// True while an entry's count and bytes agree (no earlier edit altered its count or element size
/// alone) and it is small: the element edits keep to such entries.
inline bool intact(const Entry& e) {
    return e.count <= (1u << 16) && e.size <= 64 && e.bytes.size() == e.size * e.count;
}

/// Edits of 4 bytes each: (entry, operation, a, b).
inline void edit(Bytes& in, std::vector<Entry>& es, const Shape& sh) {
    while (in.more(4)) {
        Entry& e = es[in.next() % es.size()];
        const std::uint8_t op = in.next(), a = in.next(), b = in.next();
        switch (op % 8) {
        case 0: // an element set to a boundary value (as a 4- or 8-byte integer)
        case 1:
            if (e.count > 0 && (e.size == 4 || e.size == 8) && intact(e)) {
                const std::size_t k = a % e.count;
                const std::int64_t v = boundary(b, sh);
                if (e.size == 4) {
                    const auto w = static_cast<std::int32_t>(v);
                    std::memcpy(e.bytes.data() + 4 * k, &w, 4);
                } else {
                    std::memcpy(e.bytes.data() + 8 * k, &v, 8);
                }
            }
            break;
        case 2: // cut by a elements (count and bytes together, while they agree)
            if (e.count > 0 && intact(e)) {
                const std::size_t k = std::min<std::size_t>(e.count, 1 + a % 4);
                e.count -= k;
                e.bytes.resize(e.size * e.count);
            }
            break;
        case 3: // lengthened by a elements of byte b (while count and bytes agree)
            if (intact(e)) {
                e.count += 1 + a % 4;
                e.bytes.resize(e.size * e.count, static_cast<char>(b));
            }
            break;
        case 4: // one byte changed
            if (!e.bytes.empty()) e.bytes[a % e.bytes.size()] = static_cast<char>(b);
            break;
        case 5: // the element size altered (bytes kept)
            e.size = b % 48;
            break;
        case 6: // the count field alone altered
            e.count = static_cast<std::uint64_t>(boundary(b, sh));
            break;
        case 7: // the name altered
            if (!e.name.empty()) e.name[a % e.name.size()] = static_cast<char>(b);
            break;
        }
    }
}

/// The engine's uses of an accepted state, every access checked: an out_of_range is a finding.
inline void use(const State& s, const Shape& sh) {
    const std::size_t n = sh.n(), ng = sh.ng, nw = sh.nw;
    auto need = [](bool ok, const char* what) {
        if (!ok) finding(std::string("an accepted checkpoint breaks the engine's use: ") + what);
    };
    need(s.cycles_done >= 1 && s.cycles_done < sh.cycles, "cycles_done");
    std::vector<std::int32_t> start(n + 1, 0); // contact_history's take_old
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < 13; ++k)
            (void)s.p[k].at(i);
        (void)start.at(static_cast<std::size_t>(s.id.at(i)) + 1);
    }
    for (std::size_t k = 0; k < nw; ++k)
        (void)s.p[13].at(k);
    std::vector<double> grain(ng), wall(nw);
    if (!s.x0.empty())
        for (std::size_t i = 0; i < ng; ++i)
            (void)(s.x0.at(i) + s.y0.at(i));
    std::vector<double> particle(n);
    for (const std::int32_t k : s.over) // grains and wall particles above the grid
        (void)particle.at(static_cast<std::size_t>(k));
    const std::vector<std::int32_t>* lists[5] = {&s.gg.i, &s.gw.i, &s.left.i, &s.right.i,
                                                 &s.floor.i};
    for (std::size_t k = 0; k < s.gg.i.size(); ++k) {
        (void)grain.at(static_cast<std::size_t>(s.gg.i[k]));
        (void)grain.at(static_cast<std::size_t>(s.gg.j.at(k)));
        (void)(s.gg.rsum.at(k) + s.gg.c.at(k).b[0]);
    }
    for (std::size_t k = 0; k < s.gw.i.size(); ++k) {
        (void)grain.at(static_cast<std::size_t>(s.gw.i[k]));
        (void)wall.at(static_cast<std::size_t>(s.gw.j.at(k)) - ng);
        (void)(s.gw.rsum.at(k) + s.gw.c.at(k).b[0]);
    }
    for (const PlaneCols* P : {&s.left, &s.right, &s.floor})
        for (std::size_t k = 0; k < P->i.size(); ++k) {
            (void)grain.at(static_cast<std::size_t>(P->i[k]));
            (void)P->c.at(k);
        }
    need(s.hist_on == sh.history, "history flag");
    if (s.hist_on)
        for (std::size_t h = 0; h < 5; ++h)
            for (std::size_t k = 0; k < lists[h]->size(); ++k) {
                (void)(s.hist[h].zeta.at(k) + s.hist[h].c.at(k).b[0]);
                (void)start.at(static_cast<std::size_t>(s.hist[h].key.at(k) >> 32) + 1);
            }
    for (std::size_t i = 0; i < ng; ++i) {
        if (sh.gear6) {
            for (std::size_t c = 0; c < (sh.rotation ? 3u : 2u); ++c)
                for (const auto& col : s.gear6[c])
                    (void)col.at(i);
        } else {
            (void)(s.verlet[0].at(i) + s.verlet[1].at(i));
            if (sh.rotation) (void)s.verlet[2].at(i);
        }
        if (s.snapshots > 0) (void)(s.px.at(i) + s.py.at(i));
    }
    need(s.nx == sh.nx && s.ny == sh.ny && s.bi == sh.block_intervals, "field grid");
    need(s.in_block >= 0 && s.in_block < s.bi, "field.in_block");
    const auto cells = static_cast<std::size_t>(sh.nx * sh.ny);
    const auto nfx = static_cast<std::size_t>((sh.nx + 1) * sh.ny);
    const auto nfy = static_cast<std::size_t>(sh.nx * (sh.ny + 1));
    for (std::size_t c = 0; c < cells; ++c)
        for (const auto& col : s.cells)
            (void)col.at(c);
    (void)(s.fx.at(nfx - 1) + s.bfx.at(nfx - 1) + s.fy.at(nfy - 1) + s.bfy.at(nfy - 1));
    need(s.fx.size() == nfx && s.fy.size() == nfy, "face flux sizes");
    need(s.blocks_done >= 0, "blocks_done");
    for (std::size_t b = 0; b < static_cast<std::size_t>(s.blocks_done); ++b) {
        (void)(s.blk[0].at(b * nfx + nfx - 1) + s.blk[1].at(b * nfy + nfy - 1));
        for (std::size_t k = 2; k < 5; ++k)
            (void)s.blk[k].at(b * cells + cells - 1);
    }
    for (std::size_t r = 0; r < s.led[0].size(); ++r)
        for (const auto& col : s.led)
            (void)col.at(r);
    for (std::size_t f = 0; f < s.fr_time.size(); ++f) {
        (void)s.fr_step.at(f);
        for (std::size_t i = 0; i < ng; ++i)
            (void)(s.fr_xy.at((f * ng + i) * 2 + 1) + s.fr_v.at((f * ng + i) * 2 + 1) +
                   s.fr_omega.at(f * ng + i));
    }
    need(s.fr_xy.size() == s.fr_time.size() * ng * 2, "frame sizes");
}

/// A scratch file for one input (in /dev/shm when there is one).
inline std::string scratch_file() {
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm", ec)
                                           ? std::filesystem::path("/dev/shm")
                                           : std::filesystem::temp_directory_path();
    return (base / ("gs_fuzz_ckpt_" + std::to_string(::getpid()))).string();
}

inline void checkpoint_input(const std::uint8_t* data, std::size_t size) {
    static const std::string file = scratch_file();
    const io::CheckpointId id{1, 2};
    Bytes in(data, size);
    const bool raw = size > 0 && (data[0] & 0x80);
    Shape sh;
    if (raw) {
        in.next();
        std::FILE* f = std::fopen(file.c_str(), "wb");
        if (f == nullptr) throw std::runtime_error("cannot write " + file);
        if (size > 1) std::fwrite(data + 1, 1, size - 1, f);
        std::fclose(f);
    } else {
        State s = consistent(in, sh);
        io::StateWriter w;
        visit(w, s, sh.gear6);
        std::vector<Entry> es = entries_of(w.bytes());
        edit(in, es, sh);
        io::write_checkpoint(file, id, 1, payload_of(es));
    }
    State got;
    try {
        const auto c = io::read_checkpoint(file, id);
        if (!c) finding("a checkpoint just written is not found");
        const io::CheckpointLimits limits = io::run_checkpoint_limits(sh.limits_shape());
        io::StateReader r(c->payload, &limits);
        visit(r, got, sh.gear6);
        r.finish();
        if (!r.unchecked().empty())
            finding("the entry '" + r.unchecked().front() + "' has no limit");
    } catch (const io::CheckpointCorrupt&) {
        return;
    } catch (const InputError&) {
        return;
    }
    try {
        use(got, sh);
    } catch (const std::out_of_range& e) {
        finding(std::string("an accepted checkpoint indexes out of its arrays: ") + e.what());
    }
}

} // namespace gs::fuzz::ckpt
