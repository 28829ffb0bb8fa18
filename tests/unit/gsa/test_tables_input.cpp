// `study gsa`'s inputs: what a design or response CSV may hold and how each fault is reported
// (file:line:column), from the text through parse_table and gsa_tables as the command reads
// them: holes and text in numeric factor columns, text in numeric responses, duplicate ids and
// columns, ids that match nothing, a byte-order mark, bootstrap 0, nominal factors.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "analysis/gsa/tables.hpp"
#include "engine/core/errors.hpp"

using namespace gs::analysis::gsa;

namespace {

/// A rank design of 12 runs over two numeric factors a, b and a nominal factor law, and the
/// response y = 2 a + b + 3 [law = p] (the design line of run i is i + 2).
std::string design_text() {
    std::string t = "id,seed,replica,block,a,b,law\n";
    for (int i = 0; i < 12; ++i) {
        const double a = (i * 7 % 12) / 12.0, b = (i * 5 % 12) / 12.0;
        t += std::string("r").append(std::to_string(i)) + "," + std::to_string(100 + i) + ",0,," +
             std::to_string(a) + "," + std::to_string(b) + "," +
             (i % 3 == 0   ? "p"
              : i % 3 == 1 ? "q"
                           : "s") +
             "\n";
    }
    return t;
}
std::string response_text() {
    std::string t = "id,y\n";
    for (int i = 0; i < 12; ++i) {
        const double a = (i * 7 % 12) / 12.0, b = (i * 5 % 12) / 12.0;
        t += std::string("r").append(std::to_string(i)) + "," +
             std::to_string(2 * a + b + (i % 3 == 0 ? 3 : 0)) + "\n";
    }
    return t;
}

/// The text with line `line` (1-based) replaced.
std::string with_line(const std::string& text, int line, const std::string& repl) {
    std::size_t b = 0;
    for (int l = 1; l < line; ++l)
        b = text.find('\n', b) + 1;
    const std::size_t e = text.find('\n', b);
    return text.substr(0, b) + repl + text.substr(e);
}

/// Cell `col` (0-based) of line `line` replaced.
std::string with_cell(const std::string& text, int line, int col, const std::string& v) {
    std::size_t b = 0;
    for (int l = 1; l < line; ++l)
        b = text.find('\n', b) + 1;
    const std::size_t e = text.find('\n', b);
    std::string row = text.substr(b, e - b);
    std::size_t cb = 0;
    for (int c = 0; c < col; ++c)
        cb = row.find(',', cb) + 1;
    std::size_t ce = row.find(',', cb);
    if (ce == std::string::npos) ce = row.size();
    row = row.substr(0, cb) + v + row.substr(ce);
    return with_line(text, line, row);
}

TableResult run(const std::string& d, const std::string& r, int bootstrap = 50) {
    TableOptions o;
    o.bootstrap = bootstrap;
    return gsa_tables(parse_table(d, "d.csv"), parse_table(r, "r.csv"), o);
}

const IndexRow* find(const TableResult& r, const std::string& factor, const std::string& index) {
    for (const auto& x : r.rows)
        if (x.factor == factor && x.index == index) return &x;
    return nullptr;
}

bool noted(const TableResult& r, const std::string& what) {
    for (const auto& n : r.notes)
        if (n.find(what) != std::string::npos) return true;
    return false;
}

} // namespace

TEST_CASE("gsa input: nan, inf, text or an empty cell in a numeric factor column is refused",
          "[gsa]") {
    const std::string d = design_text(), r = response_text();
    REQUIRE_NOTHROW(run(d, r));
    // Run r4 is line 6; factor a is column 5.
    for (const char* bad : {"nan", "inf", "-inf", "abc", "0x1p3", "1e999"}) {
        INFO(bad);
        CHECK_THROWS_WITH(run(with_cell(d, 6, 4, bad), r),
                          Catch::Contains("d.csv:6:5: factor 'a'") &&
                              Catch::Contains("is not a finite number") &&
                              Catch::Contains("11 of the 12 cells"));
    }
    CHECK_THROWS_WITH(run(with_cell(d, 6, 4, ""), r),
                      Catch::Contains("d.csv:6:5: factor 'a': empty cell"));
    // A number among text levels: the odd cell is the number.
    CHECK_THROWS_WITH(run(with_cell(d, 9, 6, "2"), r),
                      Catch::Contains("d.csv:9:7: factor 'law': '2' is a number"));
}

TEST_CASE("gsa input: a response column holds numbers, empty cells and nan, or text only",
          "[gsa]") {
    const std::string d = design_text(), r = response_text();
    // Line 4 is run r2.
    for (const char* bad : {"inf", "abc", "-Infinity"}) {
        INFO(bad);
        CHECK_THROWS_WITH(run(d, with_cell(r, 4, 1, bad)),
                          Catch::Contains("r.csv:4:2: response 'y'") &&
                              Catch::Contains("is not a finite number"));
    }
    for (const char* missing : {"", "nan", "NaN"}) {
        const TableResult t = run(d, with_cell(r, 4, 1, missing));
        CHECK(t.responses == std::vector<std::string>{"y"});
        REQUIRE(find(t, "a", "prcc"));
    }
    // A text column is categorical: left out with a note.
    std::string cat = "id,y,regime\n";
    for (int i = 0; i < 12; ++i)
        cat += std::string("r").append(std::to_string(i)) + "," + std::to_string(i) + "," +
               (i % 2 ? "up" : "down") + "\n";
    const TableResult t = run(d, cat);
    CHECK(t.responses == std::vector<std::string>{"y"});
    CHECK(noted(t, "'regime' is categorical"));
}

TEST_CASE("gsa input: duplicate response ids must agree, unknown ids are counted", "[gsa]") {
    const std::string d = design_text(), r = response_text();
    // r3 again (line 14) with another value: both lines named.
    CHECK_THROWS_WITH(run(d, r + "r3,99\n"),
                      Catch::Contains("r.csv:14:2: run 'r3' is listed twice") &&
                          Catch::Contains("at r.csv:5:2"));
    // The same values (also as another spelling of the number): merged, noted.
    const std::string line5 = r.substr(r.find("r3,"), r.find('\n', r.find("r3,")) - r.find("r3,"));
    const TableResult same = run(d, r + line5 + "\n" + line5 + "0\n");
    CHECK(noted(same, "2 duplicate response rows with the same values were merged"));
    CHECK(find(same, "a", "prcc")->estimate ==
          Approx(find(run(d, r), "a", "prcc")->estimate).margin(1e-15));
    // Ids not in the design: counted, the first named.
    const TableResult extra = run(d, r + "x1,5\nx2,6\n");
    CHECK(noted(extra, "2 response ids are not in the design"));
    CHECK(noted(extra, "'x1' at r.csv:14:1"));
    // No design id has a response: refused.
    CHECK_THROWS_WITH(run(d, "id,y\nq1,1\nq2,2\n"),
                      Catch::Contains("no design run has a response") &&
                          Catch::Contains("e.g. 'r0'") && Catch::Contains("e.g. 'q1'"));
    CHECK_THROWS_WITH(run(d, "id,y\n"), Catch::Contains("(it has no rows)"));
}

TEST_CASE("gsa input: two columns of one name are refused", "[gsa]") {
    const std::string d = design_text(), r = response_text();
    CHECK_THROWS_WITH(run(with_line(d, 1, "id,seed,replica,block,a,a,law"), r),
                      Catch::Contains("d.csv:1:6: the design table has two columns named 'a' "
                                      "(columns 5 and 6)"));
    std::string r2 = "id,y,y\n";
    for (int i = 0; i < 12; ++i)
        r2 += std::string("r").append(std::to_string(i)) + ",1,2\n";
    CHECK_THROWS_WITH(run(d, r2), Catch::Contains("r.csv:1:3: the response table has two "
                                                  "columns named 'y'"));
}

TEST_CASE("gsa input: a UTF-8 byte-order mark is dropped, line numbers survive quoting", "[gsa]") {
    const std::string d = design_text(), r = response_text();
    const TableResult plain = run(d, r);
    const TableResult bom =
        run(std::string("\xEF\xBB\xBF").append(d), std::string("\xEF\xBB\xBF").append(r));
    CHECK(bom.factors == plain.factors);
    CHECK(find(bom, "a", "prcc")->estimate == find(plain, "a", "prcc")->estimate);
    // The same mark left in a header cell of an already parsed table is dropped too.
    Table t = parse_table(d, "d.csv");
    t.header[0] = "\xEF\xBB\xBFid";
    TableOptions o;
    o.bootstrap = 20;
    CHECK_NOTHROW(gsa_tables(t, parse_table(r, "r.csv"), o));
    // A quoted cell over two lines and a blank line shift the lines below them.
    const Table q = parse_table("id,y\n\"a\nb\",1\n\nc,2\n", "q.csv");
    REQUIRE(q.rows.size() == 2);
    CHECK(q.lines == std::vector<std::size_t>{1, 2, 5});
    CHECK_THROWS_WITH(parse_table("id,y\n\"a,1\n", "q.csv"), Catch::Contains("q.csv:2: a quoted"));
    CHECK_THROWS_WITH(parse_table("\xEF\xBB\xBF", "q.csv"), Catch::Contains("q.csv: the file is "
                                                                            "empty"));
}

TEST_CASE("gsa input: bootstrap 0 gives estimates without bootstrap intervals, said so", "[gsa]") {
    // A Saltelli-like check would need a larger design; the rank design's eta2 of the nominal
    // law is a bootstrap interval, the numeric factors' Fisher ones are not.
    const TableResult t = run(design_text(), response_text(), 0);
    const IndexRow* eta = find(t, "law", "eta2");
    REQUIRE(eta);
    CHECK_FALSE(eta->interval);
    CHECK(std::isfinite(eta->estimate));
    CHECK(find(t, "a", "prcc")->interval);
    CHECK(noted(t, "bootstrap 0: no bootstrap intervals"));
    const std::string csv = gsa_csv(t);
    CHECK(csv.find("y,law,eta2,") != std::string::npos);
    CHECK(csv.find(",nan") == std::string::npos);
    const std::string md = gsa_report(t, "test");
    CHECK(md.find("[no interval]") != std::string::npos);
    CHECK(md.find("none (bootstrap 0)") != std::string::npos);
}

TEST_CASE("gsa input: a nominal factor gets eta2, never a rank correlation of its codes", "[gsa]") {
    const std::string d = design_text(), r = response_text();
    const TableResult t = run(d, r);
    CHECK(t.nominal == std::vector<std::string>{"law"});
    CHECK_FALSE(find(t, "law", "spearman"));
    CHECK_FALSE(find(t, "law", "prcc"));
    REQUIRE(find(t, "law", "eta2"));
    CHECK(noted(t, "nominal factors (text levels) 'law'"));
    // Renaming the levels (so that their alphabetical order changes) changes nothing.
    std::string renamed = d;
    for (std::size_t p = 0; (p = renamed.find(",p\n", p)) != std::string::npos;)
        renamed.replace(p, 3, ",z\n");
    const TableResult u = run(renamed, r);
    for (const char* f : {"a", "b"})
        CHECK(find(u, f, "prcc")->estimate == Approx(find(t, f, "prcc")->estimate).margin(1e-12));
    CHECK(find(u, "law", "eta2")->estimate ==
          Approx(find(t, "law", "eta2")->estimate).margin(1e-12));
    const std::string md = gsa_report(t, "test");
    CHECK(md.find("| law |") != std::string::npos);
}

TEST_CASE("gsa input: a text cell in a Morris design is named as such", "[gsa]") {
    // Two trajectories of k = 2 over levels {0, 1/3, 2/3, 1} (Delta 2/3).
    const std::string d = "id,seed,replica,block,a,b\n"
                          "m0,1,0,T0S0,0,0\n"
                          "m1,2,0,T0S1,0.667,0\n"
                          "m2,3,0,T0S2,0.667,0.667\n"
                          "m3,4,0,T1S0,0.333,1\n"
                          "m4,5,0,T1S1,0.333,0.333\n"
                          "m5,6,0,T1S2,1,0.333\n";
    const std::string r = "id,y\nm0,0\nm1,1\nm2,2\nm3,3\nm4,1\nm5,4\n";
    REQUIRE_NOTHROW(run(d, r));
    const std::string bad = with_cell(d, 4, 5, "abc");
    CHECK_THROWS_WITH(run(bad, r), Catch::Contains("d.csv:4:6: factor 'b': 'abc' is not a "
                                                   "finite number") &&
                                       !Catch::Contains("more than one factor"));
}
