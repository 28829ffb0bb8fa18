// XDMF sidecar of a run file (see xdmf.hpp). Both of ParaView's readers ("Xdmf3 Reader" and the
// legacy "XDMF Reader") read only plain HDF DataItems reliably: a HyperSlab or Function item
// crashes the Xdmf3 reader (vtkXdmf3DataSet::CopyShape) or is dropped by it. So every array a grid
// needs is one whole HDF5 dataset: the run file's own where it has one of the right shape (radii,
// the final state, the field's scalars), else a virtual dataset of the views file beside it
// (HDF5 VDS: a mapping onto the run file's data, no copy): one frame's positions, velocities and
// spins, the walls' points from x0 and y, the field's u from ux and uy. Every step is a spatial
// collection (grains, walls, field) inside one temporal collection, so that both readers give the
// same multiblock at every time.
#include "engine/io/xdmf.hpp"

#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "engine/io/h5file.hpp"
#include "engine/io/layout.hpp"

namespace gs::engine::io {

namespace L = layout;
namespace fs = std::filesystem;

namespace {

std::string dims_text(const std::vector<std::size_t>& dims) {
    std::string s;
    for (std::size_t i = 0; i < dims.size(); ++i) {
        if (i > 0) s += ' ';
        s += std::to_string(dims[i]);
    }
    return s;
}

std::string number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

/// Characters XML does not allow unescaped in attribute values and text.
std::string escaped(const std::string& s) {
    std::string o;
    for (const char c : s) {
        switch (c) {
        case '&':
            o += "&amp;";
            break;
        case '<':
            o += "&lt;";
            break;
        case '>':
            o += "&gt;";
            break;
        case '"':
            o += "&quot;";
            break;
        default:
            o += c;
        }
    }
    return o;
}

using Handle = detail::H5Handle;

/// One virtual dataset of the views file: `dims` (float64, NaN where the run file cannot be read),
/// made of pieces, each a block of a run-file dataset placed at an offset of the virtual one.
struct Piece {
    std::string src;                    // dataset path in the run file
    std::vector<std::size_t> src_dims;  // its full shape
    std::vector<std::size_t> src_start; // block start in it
    std::vector<std::size_t> count;     // block extent (src rank)
    std::vector<std::size_t> dst_start; // block start in the virtual dataset (virtual rank)
    std::vector<std::size_t> dst_count; // block extent there (virtual rank; same element count)
};
struct Virtual {
    std::string path;
    std::vector<std::size_t> dims;
    std::vector<Piece> pieces;
};
/// A real int32 dataset of the views file: 0 .. n-1 (the points' Polyvertex connectivity).
struct Ids {
    std::string path;
    std::size_t n = 0;
};

/// What the XDMF text refers to in the views file; written by write_views().
struct Views {
    std::vector<Virtual> virtuals;
    std::vector<Ids> ids;
};

class Writer {
  public:
    Writer(const RunFileReader& r, std::string h5, std::string views)
        : r_(r)
        , h5_(escaped(h5))
        , views_(escaped(views)) {}

    /// The dataset's shape, checked against the expected rank (and trailing extents if given).
    std::vector<std::size_t> shape(const std::string& path, std::size_t rank,
                                   std::vector<std::size_t> tail = {}) const {
        const DatasetInfo d = r_.info(path);
        bool ok = d.dims.size() == rank && (d.kind == 'f' || d.kind == 'i' || d.kind == 'u');
        for (std::size_t k = 0; ok && k < tail.size(); ++k)
            ok = d.dims[rank - tail.size() + k] == tail[k];
        if (!ok)
            throw std::runtime_error(r_.path() + ": dataset '" + path + "' has shape [" +
                                     dims_text(d.dims) + "], expected " + std::to_string(rank) +
                                     " dimensions" +
                                     (tail.empty() ? "" : " ending in [" + dims_text(tail) + "]"));
        return d.dims;
    }

    /// Throws unless the dataset holds floating-point numbers (a virtual dataset's source).
    void require_float(const std::string& path) const {
        if (r_.info(path).kind != 'f')
            throw std::runtime_error(r_.path() + ": dataset '" + path + "' is not floating point");
    }

    /// A DataItem referring to a whole run-file dataset, declared with `dims` (the dataset's own
    /// shape, or the same values with leading extents of 1).
    std::string item(const std::string& path, const std::string& indent,
                     std::vector<std::size_t> dims = {}) const {
        const DatasetInfo d = r_.info(path);
        const char* type = d.kind == 'f' ? "Float" : d.kind == 'u' ? "UInt" : "Int";
        if (dims.empty()) dims = d.dims;
        return indent + "<DataItem Dimensions=\"" + dims_text(dims) + "\" NumberType=\"" + type +
               "\" Precision=\"" + std::to_string(d.bytes) + "\" Format=\"HDF\">" + h5_ + ":" +
               path + "</DataItem>\n";
    }

    /// A DataItem referring to a dataset of the views file.
    std::string view_item(const std::string& path, const std::vector<std::size_t>& dims,
                          const char* type, int bytes, const std::string& indent) const {
        return indent + "<DataItem Dimensions=\"" + dims_text(dims) + "\" NumberType=\"" + type +
               "\" Precision=\"" + std::to_string(bytes) + "\" Format=\"HDF\">" + views_ + ":" +
               path + "</DataItem>\n";
    }

    /// Registers frame k of a [frames][n] or [frames][n][2] run-file dataset as a virtual
    /// dataset and returns its DataItem.
    std::string frame(const std::string& src, std::size_t k, const std::string& dst, Views& v,
                      const std::string& indent) const {
        require_float(src);
        const std::vector<std::size_t> d = r_.info(src).dims;
        std::vector<std::size_t> start(d.size(), 0), count = d;
        start[0] = k;
        count[0] = 1;
        const std::vector<std::size_t> out(d.begin() + 1, d.end());
        v.virtuals.push_back(
            {dst, out, {{src, d, start, count, std::vector<std::size_t>(out.size(), 0), out}}});
        return view_item(dst, out, "Float", 8, indent);
    }

    /// Two [n...] run-file datasets side by side as one [n...][2] virtual dataset (points from
    /// x and y, a vector from its components), declared with `lead` extra leading 1s.
    std::string pair(const std::string& a, const std::string& b, const std::string& dst,
                     std::size_t lead, Views& v, const std::string& indent) const {
        require_float(a);
        require_float(b);
        const std::vector<std::size_t> d = r_.info(a).dims;
        std::vector<std::size_t> out(lead, 1);
        out.insert(out.end(), d.begin(), d.end());
        out.push_back(2);
        Virtual vd{dst, out, {}};
        for (std::size_t c = 0; c < 2; ++c) {
            std::vector<std::size_t> at(out.size(), 0), n = out;
            at.back() = c;
            n.back() = 1;
            vd.pieces.push_back(
                {c == 0 ? a : b, d, std::vector<std::size_t>(d.size(), 0), d, at, n});
        }
        v.virtuals.push_back(std::move(vd));
        return view_item(dst, out, "Float", 8, indent);
    }

    const RunFileReader& reader() const { return r_; }

  private:
    const RunFileReader& r_;
    std::string h5_, views_;
};

std::string attribute(const std::string& name, const char* type, const char* centre,
                      const std::string& items, const std::string& indent) {
    return indent + "<Attribute Name=\"" + name + "\" AttributeType=\"" + type + "\" Center=\"" +
           centre + "\">\n" + items + indent + "</Attribute>\n";
}

/// n points as n Polyvertex cells of one node each; the connectivity 0..n-1 is the views file's
/// `ids` (without it the Xdmf3 reader makes no cells).
std::string polyvertex(const Writer& w, std::size_t n, const std::string& ids,
                       const std::string& indent) {
    return indent + "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" +
           std::to_string(n) + "\" NodesPerElement=\"1\">\n" +
           w.view_item(ids, {n}, "Int", 4, indent + "  ") + indent + "</Topology>\n";
}

constexpr char kGrainIds[] = "/grains/ids";
constexpr char kWallIds[] = "/walls/ids";

std::string frame_path(std::size_t k, const char* what) {
    return "/frames/" + std::to_string(k) + "/" + what;
}

/// The grains of frame k (k < 0: the final state) as a uniform grid.
std::string grains(const Writer& w, long k, std::size_t ng, Views& v, const std::string& in) {
    const RunFileReader& r = w.reader();
    const std::string a = in + "  ";
    std::ostringstream o;
    o << in << "<Grid Name=\"grains\" GridType=\"Uniform\">\n" << polyvertex(w, ng, kGrainIds, a);
    o << a << "<Geometry GeometryType=\"XY\">\n";
    if (k < 0) {
        o << w.item(L::kFinalPosition, a + "  ") << a << "</Geometry>\n"
          << attribute("velocity", "Vector", "Node", w.item(L::kFinalVelocity, a + "  "), a)
          << attribute("radius", "Scalar", "Node", w.item(L::kGrainRadius, a + "  "), a);
        if (r.has(L::kFinalOmega))
            o << attribute("spin", "Scalar", "Node", w.item(L::kFinalOmega, a + "  "), a);
    } else {
        const auto f = static_cast<std::size_t>(k);
        o << w.frame(L::kFramePositions, f, frame_path(f, "position"), v, a + "  ") << a
          << "</Geometry>\n";
        if (r.has(L::kFrameVelocities))
            o << attribute("velocity", "Vector", "Node",
                           w.frame(L::kFrameVelocities, f, frame_path(f, "velocity"), v, a + "  "),
                           a);
        o << attribute("radius", "Scalar", "Node", w.item(L::kGrainRadius, a + "  "), a);
        if (r.has(L::kFrameOmegas))
            o << attribute("spin", "Scalar", "Node",
                           w.frame(L::kFrameOmegas, f, frame_path(f, "spin"), v, a + "  "), a);
    }
    o << in << "</Grid>\n";
    return o.str();
}

std::string walls(const Writer& w, std::size_t nw, Views& v, const std::string& in) {
    const std::string a = in + "  ";
    return in + "<Grid Name=\"walls\" GridType=\"Uniform\">\n" + polyvertex(w, nw, kWallIds, a) +
           a + "<Geometry GeometryType=\"XY\">\n" +
           w.pair(L::kWallX0, L::kWallY, "/walls/position", 0, v, a + "  ") + a + "</Geometry>\n" +
           attribute("radius", "Scalar", "Node", w.item(L::kWallRadius, a + "  "), a) + in +
           "</Grid>\n";
}

struct FieldShape {
    std::size_t ny = 0, nx = 0;
    double cell = 0, x0 = 0, y0 = 0;
};

/// The field as one layer of ny x nx cells (3DCoRectMesh: both readers place it in the x-y
/// plane; a 2DCoRectMesh comes out in the y-z plane). The layer is one cell thick, z in
/// [-cell, 0], just behind the grains' plane z = 0; the data are cell-centred, XDMF's slowest
/// index first (z, y, x).
std::string field(const Writer& w, const FieldShape& s, Views& v, const std::string& in) {
    const RunFileReader& r = w.reader();
    const std::string g = L::kDisplacement;
    const std::string a = in + "  ";
    const std::vector<std::size_t> cells = {1, s.ny, s.nx};
    std::ostringstream o;
    o << in << "<Grid Name=\"field\" GridType=\"Uniform\">\n"
      << a << "<Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"2 " << s.ny + 1 << " "
      << s.nx + 1 << "\"/>\n"
      << a << "<Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
      << a << "  <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
      << number(-s.cell) << " " << number(s.y0) << " " << number(s.x0) << "</DataItem>\n"
      << a << "  <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
      << number(s.cell) << " " << number(s.cell) << " " << number(s.cell) << "</DataItem>\n"
      << a << "</Geometry>\n";
    o << attribute("u", "Vector", "Cell",
                   w.pair(L::member(g.c_str(), L::kFieldUx), L::member(g.c_str(), L::kFieldUy),
                          "/field/u", 1, v, a + "  "),
                   a);
    for (const char* name : {L::kFieldUx, L::kFieldUy, L::kFieldUxSe, L::kFieldUySe,
                             L::kFieldAreaFraction, L::kFieldJx, L::kFieldJy, L::kFieldSamples}) {
        const std::string path = L::member(g.c_str(), name);
        if (!r.has(path)) continue;
        w.shape(path, 2, {s.ny, s.nx});
        o << attribute(name, "Scalar", "Cell", w.item(path, a + "  ", cells), a);
    }
    o << in << "</Grid>\n";
    return o.str();
}

/// The XDMF text and the views file's contents.
std::string build(const RunFileReader& r, const std::string& h5_name, const std::string& views_name,
                  Views& v) {
    const bool frames = r.has(L::kFramePositions);
    const bool has_field = r.has(L::member(L::kDisplacement, L::kFieldUx));
    if (!frames && !has_field) return "";
    const Writer w(r, h5_name, views_name);

    // Shapes first: every dataset the grids use, checked before anything is written.
    std::size_t nf = 0, ng = 0;
    std::vector<double> times;
    if (frames) {
        const std::vector<std::size_t> pos = w.shape(L::kFramePositions, 3, {2});
        nf = pos[0];
        ng = pos[1];
        w.shape(L::kFrameTimes, 1, {nf});
        if (r.has(L::kFrameVelocities)) w.shape(L::kFrameVelocities, 3, {nf, ng, 2});
        if (r.has(L::kFrameOmegas)) w.shape(L::kFrameOmegas, 2, {nf, ng});
        times = r.read_doubles(L::kFrameTimes);
    } else if (r.has(L::kFinalPosition)) {
        ng = w.shape(L::kFinalPosition, 2, {2})[0];
        w.shape(L::kFinalVelocity, 2, {ng, 2});
        if (r.has(L::kFinalOmega)) w.shape(L::kFinalOmega, 1, {ng});
    }
    if (ng > 0) {
        w.shape(L::kGrainRadius, 1, {ng});
        v.ids.push_back({kGrainIds, ng});
    }
    std::size_t nw = 0;
    if (r.has(L::kWallX0)) {
        nw = w.shape(L::kWallX0, 1)[0];
        if (nw > 0) {
            w.shape(L::kWallY, 1, {nw});
            w.shape(L::kWallRadius, 1, {nw});
            v.ids.push_back({kWallIds, nw});
        }
    }
    FieldShape fs_;
    if (has_field) {
        const std::string g = L::kDisplacement;
        const std::vector<std::size_t> d = w.shape(L::member(g.c_str(), L::kFieldUx), 2);
        fs_.ny = d[0];
        fs_.nx = d[1];
        w.shape(L::member(g.c_str(), L::kFieldUy), 2, {fs_.ny, fs_.nx});
        fs_.cell = r.attr_double(g, L::kFieldCellSize);
        fs_.x0 = r.has_attr(g, "x0") ? r.attr_double(g, "x0") : 0.0;
        fs_.y0 = r.has_attr(g, "y0") ? r.attr_double(g, "y0") : 0.0;
        if (!(fs_.cell > 0) || !std::isfinite(fs_.cell))
            throw std::runtime_error(r.path() + ": " + g + "@" + L::kFieldCellSize +
                                     " is not a positive number");
    }

    std::ostringstream o;
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- grainshake run file " << escaped(h5_name) << " (with " << escaped(views_name)
      << ") for ParaView's Xdmf3 and XDMF readers; layout: docs/run-file.md. Container frame, "
         "cgs units. -->\n"
      << "<Xdmf Version=\"3.0\">\n  <Domain>\n";
    // One step: the spatial collection of what exists at frame k (k < 0: the final state).
    auto step = [&](long k, const std::string& in) {
        std::ostringstream s;
        s << in << "<Grid Name=\""
          << (k < 0 ? std::string("final state") : "frame " + std::to_string(k))
          << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
        if (k >= 0)
            s << in << "  <Time Value=\"" << number(times[static_cast<std::size_t>(k)]) << "\"/>\n";
        if (ng > 0) s << grains(w, k, ng, v, in + "  ");
        if (nw > 0) s << walls(w, nw, v, in + "  ");
        if (has_field) s << field(w, fs_, v, in + "  ");
        s << in << "</Grid>\n";
        return s.str();
    };
    if (frames) {
        o << "    <Grid Name=\"run\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
        for (std::size_t k = 0; k < nf; ++k)
            o << step(static_cast<long>(k), "      ");
        o << "    </Grid>\n";
    } else {
        o << step(-1, "    ");
    }
    o << "  </Domain>\n</Xdmf>\n";
    // The walls and the field repeat in every step; their virtual datasets are made once.
    std::vector<Virtual> unique;
    for (Virtual& x : v.virtuals) {
        bool seen = false;
        for (const Virtual& u : unique)
            seen = seen || u.path == x.path;
        if (!seen) unique.push_back(std::move(x));
    }
    v.virtuals = std::move(unique);
    return o.str();
}

std::vector<hsize_t> hs(const std::vector<std::size_t>& v) {
    return {v.begin(), v.end()};
}

/// Writes the views file at path: the virtual datasets onto src_name (the run file's name,
/// resolved by HDF5 relative to the views file's folder) and the ids. Throws naming path.
void write_views(const std::string& path, const std::string& src_name, const Views& v) {
    auto fail = [&](const std::string& what) {
        return std::runtime_error(path + ": cannot write the XDMF views file (" + what + ")");
    };
    static_assert(std::is_same_v<hid_t, Handle::Id> && std::is_same_v<herr_t, int>);
    auto closer = [](herr_t (*f)(hid_t)) -> Handle::Closer { return f; };
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), closer(H5Pclose));
    Handle fcpl(H5Pcreate(H5P_FILE_CREATE), closer(H5Pclose));
    if (!fcpl.valid() || H5Pset_obj_track_times(fcpl.get(), 0) < 0) throw fail("file properties");
    Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), closer(H5Fclose));
    if (!file.valid()) throw fail("create");
    // No object time stamps (like the run file's writer): equal run files give equal views files.
    Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), closer(H5Pclose));
    if (!gcpl.valid() || H5Pset_obj_track_times(gcpl.get(), 0) < 0) throw fail("group properties");
    const hid_t lcpl = H5P_DEFAULT;
    // The parent groups of path, made once each ("/frames/3/position": /frames, /frames/3).
    auto parents = [&](const std::string& path) {
        for (std::size_t at = path.find('/', 1); at != std::string::npos;
             at = path.find('/', at + 1)) {
            const std::string g = path.substr(0, at);
            if (H5Lexists(file.get(), g.c_str(), H5P_DEFAULT) > 0) continue;
            Handle made(H5Gcreate2(file.get(), g.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
                        closer(H5Gclose));
            if (!made.valid()) throw fail(g);
        }
    };
    for (const Ids& ids : v.ids) {
        std::vector<int> n(ids.n);
        std::iota(n.begin(), n.end(), 0);
        const hsize_t d = ids.n;
        parents(ids.path);
        Handle space(H5Screate_simple(1, &d, nullptr), closer(H5Sclose));
        Handle idcpl(H5Pcreate(H5P_DATASET_CREATE), closer(H5Pclose));
        if (!idcpl.valid() || H5Pset_obj_track_times(idcpl.get(), 0) < 0) throw fail(ids.path);
        Handle set(H5Dcreate2(file.get(), ids.path.c_str(), H5T_STD_I32LE, space.get(), lcpl,
                              idcpl.get(), H5P_DEFAULT),
                   closer(H5Dclose));
        if (!set.valid() ||
            H5Dwrite(set.get(), H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, n.data()) < 0 ||
            set.close() < 0)
            throw fail(ids.path);
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const Virtual& x : v.virtuals) {
        const std::vector<hsize_t> vd = hs(x.dims);
        Handle vspace(H5Screate_simple(static_cast<int>(vd.size()), vd.data(), nullptr),
                      closer(H5Sclose));
        Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), closer(H5Pclose));
        // NaN where the run file cannot be read (moved away), rather than HDF5's default 0.
        if (!vspace.valid() || !dcpl.valid() ||
            H5Pset_fill_value(dcpl.get(), H5T_NATIVE_DOUBLE, &nan) < 0 ||
            H5Pset_obj_track_times(dcpl.get(), 0) < 0)
            throw fail(x.path);
        for (const Piece& p : x.pieces) {
            const std::vector<hsize_t> sd = hs(p.src_dims), ss = hs(p.src_start), sc = hs(p.count),
                                       ds = hs(p.dst_start), dc = hs(p.dst_count);
            Handle sspace(H5Screate_simple(static_cast<int>(sd.size()), sd.data(), nullptr),
                          closer(H5Sclose));
            if (!sspace.valid() ||
                H5Sselect_hyperslab(sspace.get(), H5S_SELECT_SET, ss.data(), nullptr, sc.data(),
                                    nullptr) < 0 ||
                H5Sselect_hyperslab(vspace.get(), H5S_SELECT_SET, ds.data(), nullptr, dc.data(),
                                    nullptr) < 0 ||
                H5Pset_virtual(dcpl.get(), vspace.get(), src_name.c_str(), p.src.c_str(),
                               sspace.get()) < 0)
                throw fail(x.path + " from " + p.src);
        }
        if (H5Sselect_all(vspace.get()) < 0) throw fail(x.path);
        parents(x.path);
        Handle set(H5Dcreate2(file.get(), x.path.c_str(), H5T_IEEE_F64LE, vspace.get(), lcpl,
                              dcpl.get(), H5P_DEFAULT),
                   closer(H5Dclose));
        if (!set.valid() || set.close() < 0) throw fail(x.path);
    }
    if (file.close() < 0) throw fail("close");
}

} // namespace

std::string xdmf_path(const std::string& run_file) {
    const std::string ext = ".h5";
    if (run_file.size() > ext.size() && run_file.ends_with(ext))
        return run_file.substr(0, run_file.size() - ext.size()) + L::kXdmfSuffix;
    return run_file + L::kXdmfSuffix;
}

std::string xdmf_views_path(const std::string& run_file) {
    return xdmf_path(run_file) + ".h5";
}

std::string xdmf_text(const RunFileReader& r, const std::string& h5_name,
                      const std::string& views_name) {
    Views v;
    return build(r, h5_name, views_name.empty() ? xdmf_views_path(h5_name) : views_name, v);
}

std::string write_xdmf(const std::string& run_file, const std::string& read_from) {
    const RunFileReader r(read_from.empty() ? run_file : read_from);
    const std::string out = xdmf_path(run_file);
    const std::string views = xdmf_views_path(run_file);
    Views v;
    const std::string text =
        build(r, fs::path(run_file).filename().string(), fs::path(views).filename().string(), v);
    if (text.empty()) return "";
    const std::string tmp = out + L::kTmpSuffix;
    const std::string views_tmp = views + L::kTmpSuffix;
    // Both files are written under tmp names and renamed, the XML last: a failure leaves the
    // previous pair (or none), never an XML that names a missing or partial views file. The
    // views file's sources are named relative to its folder, so its rename keeps them valid.
    std::error_code ec;
    auto cleanup = [&] {
        fs::remove(tmp, ec);
        fs::remove(views_tmp, ec);
    };
    try {
        write_views(views_tmp, fs::path(run_file).filename().string(), v);
    } catch (...) {
        cleanup();
        throw;
    }
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        f << text;
        f.close();
        if (!f) {
            cleanup();
            throw std::runtime_error(out + ": cannot write the XDMF sidecar");
        }
    }
    fs::rename(views_tmp, views, ec);
    if (!ec) fs::rename(tmp, out, ec);
    if (ec) {
        cleanup();
        throw std::runtime_error(out + ": cannot rename the XDMF sidecar into place (" +
                                 ec.message() + ")");
    }
    return out;
}

} // namespace gs::engine::io
