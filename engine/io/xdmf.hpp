// XDMF sidecar of a run file (docs/run-file.md#xdmf-sidecar): an XML file beside run.h5 that
// describes its particle frames (a temporal collection of point sets: positions, velocities,
// radii, spin), the wall particles and the averaged displacement field (one layer of cells in the
// x-y plane with ux, uy, their standard errors, area fraction, jx, jy) as plain references into
// the HDF5 file and a small views file of virtual datasets beside it, so that ParaView opens the
// run without conversion in both of its XDMF readers. The shapes are read from the file itself.
#pragma once

#include <string>

namespace gs::engine::io {

class RunFileReader;

/// The sidecar's path: the run file's name with ".h5" replaced by ".xdmf" ("run.h5" ->
/// "run.xdmf", "run.failed.h5" -> "run.failed.xdmf"); ".xdmf" appended to other names.
std::string xdmf_path(const std::string& run_file);

/// The sidecar's HDF5 views file: xdmf_path + ".h5" ("run.xdmf.h5"). It holds no data of its own
/// but virtual datasets onto the run file (one frame's positions, velocities, spins; the walls'
/// points; the field's u) and the points' connectivity 0..n-1, so that every XDMF DataItem is a
/// plain HDF reference, which both of ParaView's readers read.
std::string xdmf_views_path(const std::string& run_file);

/// The XDMF text for the run file r, whose datasets are referenced as "<h5_name>:<path>" and
/// "<views_name>:<path>" (names relative to the sidecar's folder; views_name "" means the name
/// xdmf_views_path gives h5_name). "" if r has neither frames nor a field. Throws
/// std::runtime_error (naming the file and the dataset) if a dataset it describes has an unexpected
/// shape.
std::string xdmf_text(const RunFileReader& r, const std::string& h5_name,
                      const std::string& views_name = "");

/// Writes the sidecar of run_file (the XDMF file and its views file, each tmp + rename, the XML
/// last) beside it and returns the XDMF path, or returns "" and writes nothing if the file has
/// neither frames nor a field. read_from, if not empty, is the file the data are read from (the
/// run file's tmp name, before its commit renames it to run_file); the sidecar names run_file.
std::string write_xdmf(const std::string& run_file, const std::string& read_from = "");

} // namespace gs::engine::io
