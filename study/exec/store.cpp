// Results folder: ownership, locks, run states and index.csv (store.hpp).
#include "study/exec/store.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "engine/core/errors.hpp"
#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"
#include "engine/io/xdmf.hpp"
#include "engine/scene/scene_yaml.hpp"
#include "engine/text/csv.hpp"

namespace fs = std::filesystem;

namespace gs::study {

namespace layout = engine::layout;

namespace {

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": " + std::strerror(errno));
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string format_wall(double w) {
    if (!std::isfinite(w)) return "";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", w);
    return buf;
}

/// True if some open file holds an flock on path (which exists).
bool lock_held(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;
    bool held = false;
    if (::flock(fd, LOCK_SH | LOCK_NB) != 0) held = errno == EWOULDBLOCK;
    ::close(fd); // releases the probe's shared lock
    return held;
}

} // namespace

const char* state_name(RunState s) {
    switch (s) {
    case RunState::pending:
        return "pending";
    case RunState::running:
        return "running";
    case RunState::done:
        return "done";
    case RunState::failed:
        return "failed";
    }
    return "?";
}

std::optional<FileLock> FileLock::try_lock(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
        throw std::runtime_error("cannot open lock file " + path + ": " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        ::close(fd);
        if (err == EWOULDBLOCK) return std::nullopt;
        throw std::runtime_error("cannot lock " + path + ": " + std::strerror(err));
    }
    return FileLock(fd);
}

FileLock FileLock::lock(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
        throw std::runtime_error("cannot open lock file " + path + ": " + std::strerror(errno));
    while (::flock(fd, LOCK_EX) != 0) {
        if (errno == EINTR) continue;
        const int err = errno;
        ::close(fd);
        throw std::runtime_error("cannot lock " + path + ": " + std::strerror(err));
    }
    return FileLock(fd);
}

FileLock& FileLock::operator=(FileLock&& o) noexcept {
    if (this != &o) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = o.fd_;
        o.fd_ = -1;
    }
    return *this;
}

FileLock::~FileLock() {
    if (fd_ >= 0) ::close(fd_);
}

void ensure_output_folder(const std::string& dir, const std::string& where) {
    std::error_code ec;
    const fs::file_status st = fs::status(dir, ec);
    if (fs::exists(st) && !fs::is_directory(st))
        throw InputError(where + ": output folder '" + dir + "' exists and is not a folder");
    if (!fs::exists(st)) {
        fs::create_directories(dir, ec);
        if (ec)
            throw InputError(where + ": cannot create the output folder '" + dir +
                             "': " + ec.message());
    }
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
        throw InputError(where + ": output folder '" + dir +
                         "' is not writable: " + std::strerror(errno));
}

void write_file_atomic(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    std::error_code ec;
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << text;
        out.close(); // a full disk may show only here
        if (!out) {
            const int err = errno;
            fs::remove(tmp, ec); // no partial file left behind
            throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(err));
        }
    }
    fs::rename(tmp, path, ec);
    if (ec) {
        const std::string why = ec.message(); // before remove() reuses ec
        fs::remove(tmp, ec);
        throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + why);
    }
}

std::string ResultsDir::run_dir(const std::string& id) const {
    return (fs::path(root_) / layout::kRunsDir / id).string();
}

std::string ResultsDir::run_file(const std::string& id) const {
    return (fs::path(root_) / layout::kRunsDir / id / layout::kRunFile).string();
}

std::string owner_name(const std::string& root) {
    const fs::path p = fs::path(root) / layout::kSweepCopy;
    std::error_code ec;
    if (!fs::exists(p, ec)) return "";
    try {
        const YAML::Node n = YAML::Load(read_text(p.string()));
        if (n.IsMap() && n["name"].IsScalar()) return n["name"].Scalar();
    } catch (const std::exception&) {
    }
    return "?";
}

void ResultsDir::check_owner(const Sweep& sweep, const std::string& where) const {
    std::error_code ec;
    if (!fs::exists(root_, ec)) return;
    if (!fs::is_directory(root_, ec))
        throw InputError(where + ": output folder '" + root_ + "' exists and is not a folder");
    const std::string owner = owner_name(root_);
    if (owner == sweep.name) return;
    if (!owner.empty())
        throw InputError(where + ": output folder '" + root_ + "' belongs to the sweep '" + owner +
                         "' (" + (fs::path(root_) / layout::kSweepCopy).string() + "), not to '" +
                         sweep.name +
                         "'; choose another output folder (the sweep's 'output' or --out)");
    // The lock file, and the temporary sweep.yaml of another runner adopting the folder right
    // now (write_file_atomic: "sweep.yaml.tmp.<pid>"), are not foreign content: that runner's
    // adopt() holds the lock, and this runner's check under the lock decides.
    const std::string adopting = std::string(layout::kSweepCopy) + ".tmp.";
    for (const auto& e : fs::directory_iterator(root_, ec)) {
        const std::string name = e.path().filename().string();
        if (name == ".lock" || name.starts_with(adopting)) continue;
        throw InputError(where + ": output folder '" + root_ +
                         "' is not empty and has no sweep.yaml, so it is not a sweep's results "
                         "folder; choose another output folder (the sweep's 'output' or --out)");
    }
}

void ResultsDir::adopt(const Sweep& sweep, const std::string& where) const {
    // Check before creating anything, so a refused folder is left untouched; but if a lock file
    // is there, another runner may be adopting the folder right now (its sweep.yaml temp file
    // would look foreign), so then only the check under the lock counts.
    std::error_code ec;
    if (!fs::exists(fs::path(root_) / ".lock", ec)) check_owner(sweep, where);
    ensure_output_folder(root_, where);
    const FileLock lock = FileLock::lock((fs::path(root_) / ".lock").string());
    check_owner(sweep, where); // another runner may have adopted it meanwhile
    write_file_atomic((fs::path(root_) / layout::kSweepCopy).string(), sweep.text);
    ensure_output_folder((fs::path(root_) / layout::kRunsDir).string(), where);
}

std::vector<std::string> ResultsDir::partial_files(const std::string& id) const {
    const std::string tmp = layout::kTmpSuffix;
    std::vector<std::string> out;
    for (const std::string& f :
         {run_file(id), (fs::path(run_dir(id)) / layout::kFailedRunFile).string()}) {
        out.push_back(f + tmp);
        out.push_back(engine::io::xdmf_path(f) + tmp);
        out.push_back(engine::io::xdmf_views_path(f) + tmp);
    }
    return out;
}

int ResultsDir::remove_stale(const std::vector<RunSpec>& runs) const {
    int removed = 0;
    std::error_code ec;
    for (const RunSpec& r : runs) {
        const std::vector<std::string> files = partial_files(r.id);
        if (std::none_of(files.begin(), files.end(),
                         [&](const std::string& f) { return fs::exists(f, ec); }))
            continue;
        const std::optional<FileLock> claimed = claim(r.id);
        if (!claimed) continue; // being written by a live run
        for (const std::string& f : files)
            if (fs::remove(f, ec)) ++removed;
    }
    return removed;
}

void ResultsDir::remove_partial(const std::string& id) const {
    std::error_code ec;
    for (const std::string& f : partial_files(id))
        fs::remove(f, ec);
}

RunRecord ResultsDir::probe(const std::string& id, bool check_lock) const {
    RunRecord rec;
    std::error_code ec;
    const std::string file = run_file(id);
    if (fs::exists(file, ec)) {
        try {
            const engine::io::RunFileReader rd(file);
            if (rd.has_attr(layout::kProvenance, layout::kComplete)) {
                rec.state = RunState::done;
                if (rd.has_attr(layout::kProvenance, layout::kWallSeconds))
                    rec.wall_seconds = rd.attr_double(layout::kProvenance, layout::kWallSeconds);
                return rec;
            }
        } catch (const std::exception&) {
            // unreadable or partial: not a result
        }
    }
    const fs::path dir = run_dir(id);
    if (check_lock && fs::exists(dir / ".lock", ec) && lock_held((dir / ".lock").string())) {
        rec.state = RunState::running;
        return rec;
    }
    if (!fs::exists(dir / layout::kFailureYaml, ec) &&
        fs::exists(dir / layout::kFailedRunFile, ec)) {
        // The runner died before recording the failure: the engine's file says why.
        rec.state = RunState::failed;
        try {
            const engine::io::RunFileReader rd((dir / layout::kFailedRunFile).string());
            rec.error = rd.attr_string(layout::kProvenance, layout::kError);
            rec.wall_seconds = rd.attr_double(layout::kProvenance, layout::kWallSeconds);
        } catch (const std::exception& e) {
            rec.error = std::string("(unreadable run.failed.h5: ") + e.what() + ")";
        }
        return rec;
    }
    if (fs::exists(dir / layout::kFailureYaml, ec)) {
        rec.state = RunState::failed;
        try {
            const YAML::Node n = YAML::Load(read_text((dir / layout::kFailureYaml).string()));
            if (n["error"].IsScalar()) rec.error = n["error"].Scalar();
            if (n["wall_seconds"].IsScalar()) rec.wall_seconds = n["wall_seconds"].as<double>();
        } catch (const std::exception& e) {
            rec.error = std::string("(unreadable failure.yaml: ") + e.what() + ")";
        }
    }
    return rec;
}

std::optional<FileLock> ResultsDir::claim(const std::string& id) const {
    fs::create_directories(run_dir(id));
    return FileLock::try_lock((fs::path(run_dir(id)) / ".lock").string());
}

void ResultsDir::write_scene(const RunSpec& run) const {
    write_file_atomic((fs::path(run_dir(run.id)) / "scene.yaml").string(),
                      "# Resolved scene of run " + run.id + " (" + run.label() +
                          "); `study run` accepts it as a scene file.\n" +
                          engine::to_scene_text(run.scene));
}

void ResultsDir::write_failure(const std::string& id, const std::string& error, double wall) const {
    YAML::Emitter e;
    e << YAML::BeginMap << YAML::Key << "wall_seconds" << YAML::Value
      << (std::isfinite(wall) ? wall : 0.0) << YAML::Key << "error" << YAML::Value
      << YAML::DoubleQuoted << error << YAML::EndMap;
    write_file_atomic((fs::path(run_dir(id)) / layout::kFailureYaml).string(),
                      std::string("# run ") + id + " failed (study run)\n" + e.c_str() + "\n");
}

void ResultsDir::clear_failure(const std::string& id) const {
    std::error_code ec;
    fs::remove(fs::path(run_dir(id)) / layout::kFailureYaml, ec);
}

double ResultsDir::failure_time(const std::string& id) const {
    double t = -1;
    for (const char* name : {layout::kFailureYaml, layout::kFailedRunFile}) {
        struct stat st {};
        const std::string p = (fs::path(run_dir(id)) / name).string();
        if (::stat(p.c_str(), &st) != 0) continue;
        t = std::max(t, static_cast<double>(st.st_mtim.tv_sec) +
                            1e-9 * static_cast<double>(st.st_mtim.tv_nsec));
    }
    return t;
}

void ResultsDir::write_index(const Sweep& sweep, const std::vector<RunSpec>& runs,
                             const std::vector<RunRecord>& records) const {
    std::vector<std::string> head = {"id"};
    for (const std::string& k : sweep.keys())
        head.push_back(k);
    for (const char* h : {"replica", "seed", "state", "wall_seconds", "error"})
        head.emplace_back(h);
    std::string text = text::csv_row(head);
    for (std::size_t i = 0; i < runs.size(); ++i) {
        std::vector<std::string> row = {runs[i].id};
        for (const auto& kv : runs[i].params)
            row.push_back(RunSpec::display(kv.second));
        row.push_back(std::to_string(runs[i].replica));
        row.push_back(std::to_string(runs[i].seed));
        row.emplace_back(state_name(records[i].state));
        row.push_back(format_wall(records[i].wall_seconds));
        row.push_back(records[i].error);
        text += text::csv_row(row);
    }
    const FileLock lock = FileLock::lock((fs::path(root_) / ".lock").string());
    write_file_atomic((fs::path(root_) / layout::kIndexCsv).string(), text);
}

Index read_index(const std::string& root) {
    const std::string path = (fs::path(root) / layout::kIndexCsv).string();
    std::vector<std::vector<std::string>> rows;
    try {
        rows = text::parse_csv(read_text(path));
    } catch (const std::exception& e) {
        throw InputError(path + ": cannot read the index: " + e.what());
    }
    if (rows.empty() || rows[0].size() < 6 || rows[0][0] != "id")
        throw InputError(path + ":1: expected the header 'id,<keys...>,replica,seed,state,"
                                "wall_seconds,error'");
    const std::size_t nk = rows[0].size() - 6;
    Index idx;
    idx.keys.assign(rows[0].begin() + 1, rows[0].begin() + 1 + static_cast<long>(nk));
    for (std::size_t r = 1; r < rows.size(); ++r) {
        const auto& f = rows[r];
        if (f.size() != rows[0].size())
            throw InputError(path + ":" + std::to_string(r + 1) + ": expected " +
                             std::to_string(rows[0].size()) + " fields, got " +
                             std::to_string(f.size()));
        IndexRow row;
        row.id = f[0];
        row.params.assign(f.begin() + 1, f.begin() + 1 + static_cast<long>(nk));
        row.replica = f[nk + 1];
        row.seed = f[nk + 2];
        const std::string& st = f[nk + 3];
        row.record.state = st == "done"      ? RunState::done
                           : st == "failed"  ? RunState::failed
                           : st == "running" ? RunState::running
                                             : RunState::pending;
        row.record.wall_seconds = f[nk + 4].empty() ? NAN : std::atof(f[nk + 4].c_str());
        row.record.error = f[nk + 5];
        idx.rows.push_back(std::move(row));
    }
    return idx;
}

} // namespace gs::study
