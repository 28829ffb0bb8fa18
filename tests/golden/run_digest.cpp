// run_digest: the golden-run digests (tests/golden/golden.sh, docs/validation.md "Golden runs").
//   run_digest FILE        one line "<hash> <dataset|attribute> <path>" for every dataset and
//                          attribute of the run file, in path order, all but /provenance (its
//                          attributes and everything below it: times, host, git revision)
//   run_digest DIR         for every done run of the sweep folder DIR, one line per top-level
//                          group ("<run> <hash> group /fields"): the hash of that group's lines
//                          above; <run> is the run's parameters from index.csv ("key=value,...",
//                          the last component of each key), so that any change shows which runs
//                          and groups moved (run_digest FILE on two files then names the objects)
//   run_digest --model-version
//                          the model version of this build (GS_MODEL_VERSION)
// The hash (16 hex digits) is study/design/hash.hpp's stable_hash of the object's type (class,
// size, sign, order), its shape and its raw bytes as stored (variable-length strings: their
// characters), so a change of one bit anywhere in the data changes it. Exit 0, or 1 with the
// reason on stderr.

#include <hdf5.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/version.hpp"
#include "study/design/hash.hpp"
#include "study/exec/store.hpp"

namespace {

/// Closes an HDF5 identifier on scope exit.
struct Id {
    hid_t id;
    herr_t (*close)(hid_t);
    Id(hid_t i, herr_t (*c)(hid_t), const std::string& what)
        : id(i)
        , close(c) {
        if (id < 0) throw std::runtime_error("cannot open " + what);
    }
    ~Id() { close(id); }
    Id(const Id&) = delete;
    Id& operator=(const Id&) = delete;
};

void add_bytes(std::string& out, const void* p, std::size_t n) {
    out.append(static_cast<const char*>(p), n);
}

/// The type's description: class, size, and for numbers sign and byte order.
std::string type_text(hid_t t) {
    std::string s;
    const H5T_class_t c = H5Tget_class(t);
    s.append("class ").append(std::to_string(static_cast<int>(c)));
    s.append(" size ").append(std::to_string(H5Tget_size(t)));
    if (c == H5T_INTEGER)
        s.append(" sign ").append(std::to_string(static_cast<int>(H5Tget_sign(t))));
    if (c == H5T_INTEGER || c == H5T_FLOAT)
        s.append(" order ").append(std::to_string(static_cast<int>(H5Tget_order(t))));
    if (c == H5T_STRING) s.append(" vlen ").append(std::to_string(H5Tis_variable_str(t) > 0));
    return s;
}

/// Type, shape and the stored bytes of a dataset or attribute, read in its own file type.
template <class Read>
std::string content(hid_t ftype, hid_t space, Read read) {
    std::string out = type_text(ftype);
    const int rank = H5Sget_simple_extent_ndims(space);
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank > 0 ? rank : 0));
    if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    out += " dims";
    for (const hsize_t d : dims)
        out.append(" ").append(std::to_string(d));
    out += "\n";
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    if (n <= 0) return out;
    const bool vlen = H5Tget_class(ftype) == H5T_STRING && H5Tis_variable_str(ftype) > 0;
    if (vlen) {
        std::vector<char*> strings(static_cast<std::size_t>(n), nullptr);
        if (read(ftype, strings.data()) < 0) throw std::runtime_error("cannot read strings");
        for (char* s : strings) {
            const std::string v = s ? s : "";
            out.append(std::to_string(v.size())).append(":").append(v);
        }
        H5Dvlen_reclaim(ftype, space, H5P_DEFAULT, strings.data());
        return out;
    }
    std::vector<unsigned char> bytes(static_cast<std::size_t>(n) * H5Tget_size(ftype), 0);
    if (read(ftype, bytes.data()) < 0) throw std::runtime_error("cannot read data");
    add_bytes(out, bytes.data(), bytes.size());
    return out;
}

struct Walk {
    std::map<std::string, std::string> lines; // path -> "<hash> <kind> <path>"
};

std::string hash_of(const std::string& bytes) {
    return gs::study::hex16(gs::study::stable_hash(bytes));
}

void attributes(hid_t obj, const std::string& path, Walk& w) {
    H5O_info_t info; // the HDF5 1.10 API (Debian 12)
    if (H5Oget_info2(obj, &info, H5O_INFO_NUM_ATTRS) < 0)
        throw std::runtime_error("cannot inspect " + path);
    for (hsize_t i = 0; i < info.num_attrs; ++i) {
        const Id a(
            H5Aopen_by_idx(obj, ".", H5_INDEX_NAME, H5_ITER_INC, i, H5P_DEFAULT, H5P_DEFAULT),
            H5Aclose, std::string(path).append(" attribute ").append(std::to_string(i)));
        const ssize_t len = H5Aget_name(a.id, 0, nullptr);
        std::string name(static_cast<std::size_t>(len), '\0');
        H5Aget_name(a.id, static_cast<std::size_t>(len) + 1, name.data());
        const Id t(H5Aget_type(a.id), H5Tclose, path + "@" + name);
        const Id s(H5Aget_space(a.id), H5Sclose, path + "@" + name);
        const std::string key = path + "@" + name;
        const std::string c =
            content(t.id, s.id, [&](hid_t mt, void* buf) { return H5Aread(a.id, mt, buf); });
        w.lines[key] = hash_of(c) + " attribute " + key;
    }
}

herr_t visit(hid_t root, const char* name, const H5O_info_t* info, void* data) {
    Walk& w = *static_cast<Walk*>(data);
    const std::string path = std::string(name) == "." ? "/" : std::string("/").append(name);
    if (path == "/provenance" || path.starts_with("/provenance/")) return 0;
    const Id obj(H5Oopen(root, name, H5P_DEFAULT), H5Oclose, path);
    attributes(obj.id, path, w);
    if (info->type == H5O_TYPE_DATASET) {
        const Id t(H5Dget_type(obj.id), H5Tclose, path);
        const Id s(H5Dget_space(obj.id), H5Sclose, path);
        const std::string c = content(t.id, s.id, [&](hid_t mt, void* buf) {
            return H5Dread(obj.id, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
        });
        w.lines[path] = hash_of(c) + " dataset " + path;
    }
    return 0;
}

std::vector<std::string> digest(const std::string& file) {
    const Id f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, file);
    Walk w;
    if (H5Ovisit2(f.id, H5_INDEX_NAME, H5_ITER_INC, visit, &w, H5O_INFO_BASIC) < 0)
        throw std::runtime_error("cannot walk " + file);
    std::vector<std::string> out;
    for (const auto& [path, line] : w.lines)
        out.push_back(line);
    if (out.empty()) throw std::runtime_error(file + ": no dataset");
    return out;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: run_digest FILE | DIR | --model-version\n");
        return 2;
    }
    try {
        const std::string arg = argv[1];
        if (arg == "--model-version") {
            std::printf("%d\n", gs::engine::build::model_version);
            return 0;
        }
        if (std::filesystem::is_directory(arg)) {
            const gs::study::Index idx = gs::study::read_index(arg);
            std::size_t done = 0;
            for (const gs::study::IndexRow& row : idx.rows) {
                if (row.record.state != gs::study::RunState::done) continue;
                std::string label;
                for (std::size_t k = 0; k < idx.keys.size(); ++k)
                    label.append(k ? "," : "")
                        .append(idx.keys[k].substr(idx.keys[k].rfind('.') + 1))
                        .append("=")
                        .append(row.params[k]);
                label += ",replica=" + row.replica;
                std::map<std::string, std::string> groups; // "/fields" -> its lines
                for (const std::string& l : digest(gs::study::ResultsDir(arg).run_file(row.id))) {
                    const std::size_t p = l.find(' ', l.find(' ') + 1) + 1; // the path
                    const std::size_t e = l.find_first_of("/@", p + 1);
                    groups[l.substr(p, e == std::string::npos ? e : e - p)] += l + "\n";
                }
                for (const auto& [g, lines] : groups)
                    std::printf("%s %s group %s\n", label.c_str(), hash_of(lines).c_str(),
                                g.c_str());
                ++done;
            }
            if (done == 0) throw std::runtime_error(arg + ": no done run in index.csv");
            return 0;
        }
        for (const std::string& l : digest(arg))
            std::printf("%s\n", l.c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "run_digest: %s\n", e.what());
        return 1;
    }
}
