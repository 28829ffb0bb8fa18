// The MPI launcher's environment (launcher.hpp): OpenMPI's variables first, then the PMI ones
// (PMI_SIZE, PMI_RANK) other launchers set.
#include "study/exec/launcher.hpp"

#include <cctype>
#include <cstdlib>
#include <string>

namespace gs::study {

namespace {

int env_int(const char* a, const char* b, int fallback) {
    for (const char* name : {a, b}) {
        const char* v = std::getenv(name);
        if (v && *v) return std::atoi(v);
    }
    return fallback;
}

} // namespace

int launcher_size() {
    return env_int("OMPI_COMM_WORLD_SIZE", "PMI_SIZE", 1);
}

int launcher_rank() {
    return env_int("OMPI_COMM_WORLD_RANK", "PMI_RANK", 0);
}

bool launcher_is_openmpi() {
    const char* v = std::getenv("OMPI_COMM_WORLD_SIZE");
    return v && *v;
}

bool launcher_recovery() {
    const char* v = std::getenv("OMPI_MCA_orte_enable_recovery");
    if (!v) return false;
    std::string s(v);
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s == "1" || s == "true" || s == "yes" || s == "on" || s == "enabled";
}

} // namespace gs::study
