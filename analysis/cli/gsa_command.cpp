// `study gsa` (gsa_command.hpp): reads the two CSV files, runs analysis/gsa/tables and writes
// DIR/gsa.csv and DIR/report.md.
#include "analysis/cli/gsa_command.hpp"

#include <boost/program_options.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "analysis/gsa/tables.hpp"
#include "analysis/options/options.hpp"
#include "engine/core/errors.hpp"
#include "engine/text/options.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace gs::analysis {
namespace {

/// A CSV file as a gsa::Table: a regular file (not a folder, FIFO or device) of at most 1 GB.
gsa::Table read_table(const std::string& path, const std::string& what) {
    std::error_code ec;
    const auto st = fs::status(path, ec);
    if (ec || !fs::exists(st)) throw InputError(path + ": no such " + what + " file");
    if (fs::is_directory(st))
        throw InputError(path + ": is a directory, not a " + what + " CSV file");
    if (!fs::is_regular_file(st))
        throw InputError(path + ": not a regular file (a " + what + " CSV file is expected)");
    const auto size = fs::file_size(path, ec);
    if (ec || size > (std::uintmax_t{1} << 30))
        throw InputError(path + ": the " + what + " file is larger than 1 GB");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the " + what + " file");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(path + ": cannot read the " + what + " file");
    return gsa::parse_table(text.str(), path);
}

} // namespace

int gsa_command(int argc, char** argv) {
    po::options_description opts(
        "study gsa --design DESIGN.csv --responses RESPONSES.csv [options]\n\n"
        "Global sensitivity indices from CSV files. DESIGN.csv: the columns id,seed,replica,block, "
        "then the grid keys, then the sampled factors (as `study design --csv` writes it); "
        "RESPONSES.csv: the column id, then one numeric column per response. Writes "
        "OUT/gsa.csv (response,factor,index,estimate,lo,hi[,grid]) and OUT/report.md.\n\noptions");
    opts.add_options()("help,h", "show this help")("design", po::value<std::string>(),
                                                   "design CSV file")(
        "responses", po::value<std::string>(), "responses CSV file (id + one column per response)")(
        "method", po::value<std::string>()->default_value(""),
        "morris | saltelli | rank (default: from the design's blocks)")(
        "factors", po::value<std::string>(),
        "comma-separated factor columns (default: the last k columns, k from the blocks)")(
        "levels", po::value<int>()->default_value(4), "morris: the design's grid levels p")(
        "bootstrap", po::value<int>()->default_value(1000),
        "bootstrap resamples (0: no bootstrap intervals, lo and hi left empty)")(
        "confidence", po::value<double>()->default_value(0.95, "0.95"), "level of the intervals")(
        "seed", po::value<unsigned long long>()->default_value(1),
        "bootstrap seed")("out,o", po::value<std::string>()->default_value("gsa"), "output folder");
    try {
        const po::variables_map vm = text::parse_options(argc, argv, opts, {}, "gsa");
        if (vm.count("help")) {
            std::cout << opts << "\n";
            return 0;
        }
        if (!vm.count("design") || !vm.count("responses"))
            throw InputError("needs --design and --responses (see 'study gsa --help')");
        gsa::TableOptions o;
        o.method = vm["method"].as<std::string>();
        if (vm.count("factors")) o.factors = split_names(vm["factors"].as<std::string>());
        o.levels = vm["levels"].as<int>();
        o.bootstrap = vm["bootstrap"].as<int>();
        o.confidence = vm["confidence"].as<double>();
        o.seed = vm["seed"].as<unsigned long long>();
        if (o.levels < 2 || o.levels % 2 != 0)
            throw InputError("--levels: expected an even number >= 2, got " +
                             std::to_string(o.levels));
        if (o.bootstrap < 0) throw InputError("--bootstrap: expected a count >= 0");
        if (!(o.confidence > 0 && o.confidence < 1))
            throw InputError("--confidence: expected a level in (0, 1)");
        const std::string dpath = vm["design"].as<std::string>();
        const std::string rpath = vm["responses"].as<std::string>();
        const auto design = read_table(dpath, "design");
        const auto resp = read_table(rpath, "responses");
        // The tables name their files (file:line:column) in every error.
        const gsa::TableResult r = gsa::gsa_tables(design, resp, o);
        std::string cmdline = "study";
        for (int a = 0; a < argc; ++a)
            cmdline += std::string(" ") + argv[a];
        const std::string out = vm["out"].as<std::string>();
        gsa::write_gsa(r, out, cmdline);
        std::cout << "study gsa: " << r.method << ", " << r.factors.size() << " factors, "
                  << r.responses.size() << " responses, " << r.grid_points.size()
                  << " grid points -> " << out << "/gsa.csv, " << out << "/report.md\n";
        for (const std::string& n : r.notes)
            std::cout << "  note: " << n << "\n";
        return 0;
    } catch (const InputError& e) {
        std::cerr << "study gsa: " << e.what() << "\n";
        return 2;
    }
}

} // namespace gs::analysis
