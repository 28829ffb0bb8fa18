// Global sensitivity from design and response tables: the same indices as the estimators on
// the same outputs (Saltelli with a grid axis and replicas, Morris with text-valued factors),
// missing responses, inconsistent tables, and the gsa.csv columns.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/gsa/estimators.hpp"
#include "analysis/gsa/tables.hpp"
#include "engine/core/errors.hpp"
#include "study/design/design.hpp"

using namespace gs::analysis::gsa;
namespace sd = gs::study::design;
namespace fs = std::filesystem;

namespace {

double model(const std::vector<double>& x, double g) {
    return g * std::sin(x[0]) + 7 * std::sin(x[1]) * std::sin(x[1]) +
           0.1 * std::pow(x[2], 4) * std::sin(x[0]);
}

/// Design and response tables of a design crossed with a grid key "g" in {1, 2} and two
/// replicas whose responses differ by +-noise (their mean is the model).
void tables(const sd::Design& d, Table& design, Table& resp, double noise) {
    design.header = {"id", "seed", "replica", "block", "g"};
    for (const auto& f : d.factors)
        design.header.push_back(f.key);
    resp.header = {"id", "y", "regime"};
    const auto pts = sd::generate(d, 5);
    int id = 0;
    for (const double g : {1.0, 2.0})
        for (const auto& p : pts)
            for (int rep = 0; rep < 2; ++rep) {
                std::vector<std::string> row = {std::string("r").append(std::to_string(id)),
                                                std::to_string(1000 + id), std::to_string(rep),
                                                p.block, g == 1.0 ? "1" : "2"};
                std::vector<double> x;
                for (std::size_t j = 0; j < d.factors.size(); ++j) {
                    const sd::Value v = sd::map_unit(d.factors[j].dist, p.u[j]);
                    row.push_back(v.text);
                    x.push_back(v.number);
                }
                design.rows.push_back(row);
                const double y = model(x, g) + (rep == 0 ? noise : -noise);
                std::ostringstream ys;
                ys.precision(17);
                ys << y;
                resp.rows.push_back(
                    {std::string("r").append(std::to_string(id)), ys.str(), y > 4 ? "up" : "down"});
                ++id;
            }
}

const IndexRow* find(const TableResult& r, const std::string& grid, const std::string& factor,
                     const std::string& index) {
    for (const auto& x : r.rows)
        if (x.grid == grid && x.factor == factor && x.index == index) return &x;
    return nullptr;
}

} // namespace

TEST_CASE("gsa tables: Saltelli indices per grid point equal the estimators' on the same outputs",
          "[gsa]") {
    sd::Design d;
    d.method = sd::Method::saltelli;
    d.count = 64;
    d.second_order = true;
    for (const char* k : {"a", "b", "c"})
        d.factors.push_back({k, sd::Uniform{-M_PI, M_PI}});
    Table design, resp;
    tables(d, design, resp, 0.25);
    TableOptions o;
    o.bootstrap = 50;
    const TableResult r = gsa_tables(design, resp, o);
    CHECK(r.method == "saltelli");
    CHECK(r.factors == std::vector<std::string>{"a", "b", "c"});
    CHECK(r.grid_keys == std::vector<std::string>{"g"});
    CHECK(r.grid_points == std::vector<std::string>{"g=1", "g=2"});
    CHECK(r.responses == std::vector<std::string>{"y"}); // "regime" is categorical
    for (const double g : {1.0, 2.0}) {
        // The same outputs by hand: the model itself (the replicas' noise averages out).
        SaltelliOutputs y;
        y.AB.assign(3, {});
        y.BA.assign(3, {});
        for (const auto& p : sd::generate(d, 5)) {
            std::vector<double> x;
            for (std::size_t j = 0; j < 3; ++j)
                x.push_back(sd::map_unit(d.factors[j].dist, p.u[j]).number);
            const double v = model(x, g);
            if (p.block == "A")
                y.A.push_back(v);
            else if (p.block == "B")
                y.B.push_back(v);
            else if (p.block[0] == 'A')
                y.AB[p.block[2] - '1'].push_back(v);
            else
                y.BA[p.block[2] - '1'].push_back(v);
        }
        Options eo;
        eo.bootstrap = 50;
        const SaltelliIndices s = saltelli(y, eo);
        const std::string grid = g == 1.0 ? "g=1" : "g=2";
        for (std::size_t i = 0; i < 3; ++i) {
            const std::string f = d.factors[i].key;
            REQUIRE(find(r, grid, f, "S1"));
            // Text round trip of the factors (shortest round-trip) and the averaged noise
            // (+-0.25 exactly cancelling up to rounding): equal to ~1e-12.
            CHECK(find(r, grid, f, "S1")->estimate == Approx(s.S1[i].estimate).margin(1e-12));
            CHECK(find(r, grid, f, "ST")->estimate == Approx(s.ST[i].estimate).margin(1e-12));
            CHECK(find(r, grid, f, "S1")->lo == Approx(s.S1[i].lo).margin(1e-12));
            REQUIRE(find(r, grid, f, "prcc"));
        }
        REQUIRE(find(r, grid, "a", "S2:c"));
        CHECK(find(r, grid, "a", "S2:c")->estimate == Approx(s.S2[0][2].estimate).margin(1e-12));
    }
    // A doubled sin(x1) term at g = 2 raises S1 of a.
    CHECK(find(r, "g=2", "a", "S1")->estimate > find(r, "g=1", "a", "S1")->estimate);

    // gsa.csv columns, and a missing response leaves its base row out with a note.
    const fs::path dir = fs::path(GS_BINARY_DIR) / "gsa-scratch";
    fs::remove_all(dir);
    write_gsa(r, dir.string(), "test");
    std::ifstream in(dir / "gsa.csv");
    std::string header;
    std::getline(in, header);
    CHECK(header == "response,factor,index,estimate,lo,hi,grid");
    CHECK(fs::exists(dir / "report.md"));
    Table partial = resp;
    partial.rows.erase(partial.rows.begin() + 2,
                       partial.rows.begin() + 4); // both replicas of one run
    const TableResult q = gsa_tables(design, partial, o);
    CHECK(q.missing == 2);
    bool noted = false;
    for (const auto& n : q.notes)
        noted = noted || n.find("1 Saltelli base rows left out") != std::string::npos;
    CHECK(noted);
}

TEST_CASE("gsa tables: Morris from text values equals the estimator on the same trajectories",
          "[gsa]") {
    sd::Design d;
    d.method = sd::Method::morris;
    d.count = 12;
    d.factors = {{"a", sd::Uniform{-M_PI, M_PI}},
                 {"b", sd::Uniform{-M_PI, M_PI}},
                 {"c", sd::Uniform{-M_PI, M_PI}}};
    Table design, resp;
    tables(d, design, resp, 0.0);
    TableOptions o;
    o.bootstrap = 40;
    const TableResult r = gsa_tables(design, resp, o);
    CHECK(r.method == "morris");
    std::vector<MorrisTrajectory> ts(12);
    const auto pts = sd::generate(d, 5);
    for (std::size_t q = 0; q < pts.size(); ++q) {
        std::vector<double> x;
        for (std::size_t j = 0; j < 3; ++j)
            x.push_back(sd::map_unit(d.factors[j].dist, pts[q].u[j]).number);
        auto& t = ts[static_cast<std::size_t>(pts[q].group)];
        t.y.push_back(model(x, 1.0));
        if (pts[q].step > 0)
            for (int j = 0; j < 3; ++j)
                if (pts[q].u[j] != pts[q - 1].u[j]) {
                    t.factor.push_back(j);
                    t.sign.push_back(pts[q].u[j] > pts[q - 1].u[j] ? 1 : -1);
                }
    }
    Options eo;
    eo.bootstrap = 40;
    const MorrisIndices m = morris(ts, 3, sd::morris_delta(4), eo);
    for (std::size_t i = 0; i < 3; ++i) {
        const std::string f = d.factors[i].key;
        CHECK(find(r, "g=1", f, "mu_star")->estimate == Approx(m.mu_star[i].estimate).margin(1e-9));
        CHECK(find(r, "g=1", f, "sigma")->estimate == Approx(m.sigma[i].estimate).margin(1e-9));
        CHECK(find(r, "g=1", f, "mu")->hi == Approx(m.mu[i].hi).margin(1e-9));
    }
}

TEST_CASE("gsa tables: inconsistent tables are refused with the row and column", "[gsa]") {
    sd::Design d;
    d.method = sd::Method::saltelli;
    d.count = 4;
    d.factors = {{"a", sd::Uniform{0, 1}}, {"b", sd::Uniform{0, 1}}, {"c", sd::Uniform{0, 1}}};
    Table design, resp;
    tables(d, design, resp, 0.0);
    TableOptions o;
    o.bootstrap = 10;
    Table bad = design;
    bad.header[3] = "blocks";
    CHECK_THROWS_WITH(gsa_tables(bad, resp, o), Catch::Contains("id,seed,replica,block"));
    bad = design;
    bad.rows.erase(bad.rows.begin() + 4, bad.rows.begin() + 6); // an AB1 block of both replicas
    CHECK_THROWS_AS(gsa_tables(bad, resp, o), gs::InputError);
    o.factors = {"zz"};
    CHECK_THROWS_WITH(gsa_tables(design, resp, o), Catch::Contains("'zz' is not a column"));
    o.factors = {};
    o.method = "sobol";
    CHECK_THROWS_WITH(gsa_tables(design, resp, o), Catch::Contains("unknown method"));
    o.method = "morris";
    CHECK_THROWS_WITH(gsa_tables(design, resp, o), Catch::Contains("T<t>S<s>"));
    Table r2 = resp;
    r2.header[0] = "run";
    o.method = "";
    CHECK_THROWS_WITH(gsa_tables(design, r2, o), Catch::Contains("column id"));
}
