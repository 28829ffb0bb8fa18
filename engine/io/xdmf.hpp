// XDMF sidecar of a run file (docs/run-file.md#xdmf-sidecar): an XML file beside run.h5 that
// describes its particle frames (a temporal collection of point sets: positions, velocities,
// radii, spin), the wall particles and the averaged displacement field (a 2D cell grid with ux,
// uy, their standard errors, area fraction, jx, jy) as references into the HDF5 file, so that
// ParaView opens the run without conversion. The shapes are read from the file itself.
#pragma once

#include <string>

namespace gs::engine::io {

class RunFileReader;

/// The sidecar's path: the run file's name with ".h5" replaced by ".xdmf" ("run.h5" ->
/// "run.xdmf", "run.failed.h5" -> "run.failed.xdmf"); ".xdmf" appended to other names.
std::string xdmf_path(const std::string& run_file);

/// The XDMF text for the run file r, whose datasets are referenced as "<h5_name>:<path>"
/// (h5_name relative to the sidecar's folder). "" if r has neither frames nor a field.
/// Throws std::runtime_error (naming the file and the dataset) if a dataset it describes has an
/// unexpected shape.
std::string xdmf_text(const RunFileReader& r, const std::string& h5_name);

/// Writes the sidecar of run_file atomically (tmp + rename) beside it and returns its path, or
/// returns "" and writes nothing if the file has neither frames nor a field.
std::string write_xdmf(const std::string& run_file);

} // namespace gs::engine::io
