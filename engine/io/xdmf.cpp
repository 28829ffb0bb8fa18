// XDMF sidecar of a run file (see xdmf.hpp). XDMF 3 (the format ParaView's "Xdmf3 Reader"
// reads): one Domain with up to three grids, each dataset a reference "<file>.h5:<path>" with the
// shape and type the HDF5 file holds.
#include "engine/io/xdmf.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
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

class Writer {
  public:
    Writer(const RunFileReader& r, std::string h5)
        : r_(r)
        , h5_(escaped(h5)) {}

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

    /// A DataItem referring to the whole dataset.
    std::string item(const std::string& path, const std::string& indent) const {
        const DatasetInfo d = r_.info(path);
        const char* type = d.kind == 'f' ? "Float" : d.kind == 'u' ? "UInt" : "Int";
        return indent + "<DataItem Dimensions=\"" + dims_text(d.dims) + "\" NumberType=\"" + type +
               "\" Precision=\"" + std::to_string(d.bytes) + "\" Format=\"HDF\">" + h5_ + ":" +
               path + "</DataItem>\n";
    }

    /// A HyperSlab DataItem selecting frame k of a [frames][...] dataset.
    std::string frame(const std::string& path, std::size_t k, const std::string& indent) const {
        const std::vector<std::size_t> d = r_.info(path).dims;
        const std::size_t rank = d.size();
        std::vector<std::size_t> start(rank, 0), stride(rank, 1), count = d;
        start[0] = k;
        count[0] = 1;
        const std::vector<std::size_t> out(d.begin() + 1, d.end());
        return indent + "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" + dims_text(out) +
               "\" Type=\"HyperSlab\">\n" + indent + "  <DataItem Dimensions=\"3 " +
               std::to_string(rank) + "\" NumberType=\"UInt\" Format=\"XML\">" + dims_text(start) +
               " " + dims_text(stride) + " " + dims_text(count) + "</DataItem>\n" +
               item(path, indent + "  ") + indent + "</DataItem>\n";
    }

  private:
    const RunFileReader& r_;
    std::string h5_;
};

std::string attribute(const std::string& name, const char* type, const char* centre,
                      const std::string& items, const std::string& indent) {
    return indent + "<Attribute Name=\"" + name + "\" AttributeType=\"" + type + "\" Center=\"" +
           centre + "\">\n" + items + indent + "</Attribute>\n";
}

/// Two [n] datasets joined into [n][2] points (ParaView's XY geometry).
std::string joined(const Writer& w, const std::string& a, const std::string& b, std::size_t n,
                   const std::string& indent) {
    return indent + "<DataItem ItemType=\"Function\" Function=\"JOIN($0, $1)\" Dimensions=\"" +
           std::to_string(n) + " 2\">\n" + w.item(a, indent + "  ") + w.item(b, indent + "  ") +
           indent + "</DataItem>\n";
}

std::string polyvertex(std::size_t n, const std::string& indent) {
    return indent + "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" +
           std::to_string(n) + "\" NodesPerElement=\"1\"/>\n";
}

std::string grains_frames(const RunFileReader& r, const Writer& w) {
    const std::vector<std::size_t> pos = w.shape(L::kFramePositions, 3, {2});
    const std::size_t nf = pos[0], ng = pos[1];
    w.shape(L::kFrameTimes, 1, {nf});
    w.shape(L::kGrainRadius, 1, {ng});
    const bool vel = r.has(L::kFrameVelocities), spin = r.has(L::kFrameOmegas);
    if (vel) w.shape(L::kFrameVelocities, 3, {nf, ng, 2});
    if (spin) w.shape(L::kFrameOmegas, 2, {nf, ng});
    const std::vector<double> times = r.read_doubles(L::kFrameTimes);
    std::ostringstream o;
    o << "    <Grid Name=\"grains\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < nf; ++k) {
        const std::string in = "        ";
        o << "      <Grid Name=\"frame " << k << "\" GridType=\"Uniform\">\n"
          << in << "<Time Value=\"" << number(times[k]) << "\"/>\n"
          << polyvertex(ng, in) << in << "<Geometry GeometryType=\"XY\">\n"
          << w.frame(L::kFramePositions, k, in + "  ") << in << "</Geometry>\n";
        if (vel)
            o << attribute("velocity", "Vector", "Node", w.frame(L::kFrameVelocities, k, in + "  "),
                           in);
        o << attribute("radius", "Scalar", "Node", w.item(L::kGrainRadius, in + "  "), in);
        if (spin)
            o << attribute("spin", "Scalar", "Node", w.frame(L::kFrameOmegas, k, in + "  "), in);
        o << "      </Grid>\n";
    }
    o << "    </Grid>\n";
    return o.str();
}

/// Without frames: the final state, one point set.
std::string grains_final(const Writer& w) {
    const std::size_t ng = w.shape(L::kFinalPosition, 2, {2})[0];
    w.shape(L::kGrainRadius, 1, {ng});
    w.shape(L::kFinalVelocity, 2, {ng, 2});
    w.shape(L::kFinalOmega, 1, {ng});
    const std::string in = "      ";
    return "    <Grid Name=\"grains (final state)\" GridType=\"Uniform\">\n" + polyvertex(ng, in) +
           in + "<Geometry GeometryType=\"XY\">\n" + w.item(L::kFinalPosition, in + "  ") + in +
           "</Geometry>\n" +
           attribute("velocity", "Vector", "Node", w.item(L::kFinalVelocity, in + "  "), in) +
           attribute("radius", "Scalar", "Node", w.item(L::kGrainRadius, in + "  "), in) +
           attribute("spin", "Scalar", "Node", w.item(L::kFinalOmega, in + "  "), in) +
           "    </Grid>\n";
}

std::string walls(const Writer& w) {
    const std::size_t nw = w.shape(L::kWallX0, 1)[0];
    if (nw == 0) return "";
    w.shape(L::kWallY, 1, {nw});
    w.shape(L::kWallRadius, 1, {nw});
    const std::string in = "      ";
    return "    <Grid Name=\"walls\" GridType=\"Uniform\">\n" + polyvertex(nw, in) + in +
           "<Geometry GeometryType=\"XY\">\n" + joined(w, L::kWallX0, L::kWallY, nw, in + "  ") +
           in + "</Geometry>\n" +
           attribute("radius", "Scalar", "Node", w.item(L::kWallRadius, in + "  "), in) +
           "    </Grid>\n";
}

std::string field(const RunFileReader& r, const Writer& w) {
    const std::string g = L::kDisplacement;
    const std::vector<std::size_t> d = w.shape(L::member(g.c_str(), L::kFieldUx), 2);
    const std::size_t ny = d[0], nx = d[1];
    const double cell = r.attr_double(g, L::kFieldCellSize);
    const double x0 = r.has_attr(g, "x0") ? r.attr_double(g, "x0") : 0.0;
    const double y0 = r.has_attr(g, "y0") ? r.attr_double(g, "y0") : 0.0;
    const std::string in = "      ";
    std::ostringstream o;
    // Cells [ix c, (ix+1) c) x [iy c, (iy+1) c) from (x0, y0): (ny+1) x (nx+1) nodes, the
    // data cell-centred; XDMF lists the slowest index first (y, then x).
    o << "    <Grid Name=\"field\" GridType=\"Uniform\">\n"
      << in << "<Topology TopologyType=\"2DCoRectMesh\" Dimensions=\"" << ny + 1 << " " << nx + 1
      << "\"/>\n"
      << in << "<Geometry GeometryType=\"ORIGIN_DXDY\">\n"
      << in << "  <DataItem Dimensions=\"2\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
      << number(y0) << " " << number(x0) << "</DataItem>\n"
      << in << "  <DataItem Dimensions=\"2\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
      << number(cell) << " " << number(cell) << "</DataItem>\n"
      << in << "</Geometry>\n";
    const std::string ux = L::member(g.c_str(), L::kFieldUx);
    const std::string uy = L::member(g.c_str(), L::kFieldUy);
    w.shape(uy, 2, {ny, nx});
    o << attribute("u", "Vector", "Cell",
                   in + "  <DataItem ItemType=\"Function\" Function=\"JOIN($0, $1)\" " +
                       "Dimensions=\"" + dims_text({ny, nx, 2}) + "\">\n" +
                       w.item(ux, in + "    ") + w.item(uy, in + "    ") + in + "  </DataItem>\n",
                   in);
    for (const char* name : {L::kFieldUx, L::kFieldUy, L::kFieldUxSe, L::kFieldUySe,
                             L::kFieldAreaFraction, L::kFieldJx, L::kFieldJy, L::kFieldSamples}) {
        const std::string path = L::member(g.c_str(), name);
        if (!r.has(path)) continue;
        w.shape(path, 2, {ny, nx});
        o << attribute(name, "Scalar", "Cell", w.item(path, in + "  "), in);
    }
    o << "    </Grid>\n";
    return o.str();
}

} // namespace

std::string xdmf_path(const std::string& run_file) {
    const std::string ext = ".h5";
    if (run_file.size() > ext.size() && run_file.ends_with(ext))
        return run_file.substr(0, run_file.size() - ext.size()) + L::kXdmfSuffix;
    return run_file + L::kXdmfSuffix;
}

std::string xdmf_text(const RunFileReader& r, const std::string& h5_name) {
    const bool frames = r.has(L::kFramePositions);
    const bool has_field = r.has(L::member(L::kDisplacement, L::kFieldUx));
    if (!frames && !has_field) return "";
    const Writer w(r, h5_name);
    std::ostringstream o;
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- grainshake run file " << escaped(h5_name)
      << " for ParaView (Xdmf3 reader); layout: docs/run-file.md. Container frame, cgs units. "
         "-->\n"
      << "<Xdmf Version=\"3.0\">\n  <Domain>\n";
    if (frames)
        o << grains_frames(r, w);
    else if (r.has(L::kFinalPosition))
        o << grains_final(w);
    if (r.has(L::kWallX0)) o << walls(w);
    if (has_field) o << field(r, w);
    o << "  </Domain>\n</Xdmf>\n";
    return o.str();
}

std::string write_xdmf(const std::string& run_file) {
    const RunFileReader r(run_file);
    const std::string text = xdmf_text(r, fs::path(run_file).filename().string());
    if (text.empty()) return "";
    const std::string out = xdmf_path(run_file);
    const std::string tmp = out + L::kTmpSuffix;
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!(f << text) || !f.flush()) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw std::runtime_error(out + ": cannot write the XDMF sidecar");
        }
    }
    std::error_code ec;
    fs::rename(tmp, out, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw std::runtime_error(out + ": cannot rename the XDMF sidecar into place");
    }
    return out;
}

} // namespace gs::engine::io
