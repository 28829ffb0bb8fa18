// MPI launcher detection (study/exec/launcher.hpp): world size and rank from OpenMPI's and PMI's
// variables, and whether OpenMPI's mpirun runs with --enable-recovery. `study run` uses these to
// take the MPI executor, and a build without MPI to refuse (tests/study/nompi.sh runs that).

#include "study/exec/launcher.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <map>
#include <optional>
#include <string>

using namespace gs::study;

namespace {

/// Sets (or, with nullopt, unsets) environment variables for one scope, restoring them after.
class Env {
  public:
    explicit Env(const std::map<std::string, std::optional<std::string>>& vars) {
        for (const auto& [name, value] : vars) {
            const char* old = std::getenv(name.c_str());
            saved_[name] = old ? std::optional<std::string>(old) : std::nullopt;
            set(name, value);
        }
    }
    ~Env() {
        for (const auto& [name, value] : saved_)
            set(name, value);
    }
    Env(const Env&) = delete;
    Env& operator=(const Env&) = delete;

  private:
    static void set(const std::string& name, const std::optional<std::string>& value) {
        if (value)
            ::setenv(name.c_str(), value->c_str(), 1);
        else
            ::unsetenv(name.c_str());
    }
    std::map<std::string, std::optional<std::string>> saved_;
};

const std::optional<std::string> unset;

} // namespace

TEST_CASE("study: no launcher means one rank") {
    const Env env({{"OMPI_COMM_WORLD_SIZE", unset},
                   {"OMPI_COMM_WORLD_RANK", unset},
                   {"PMI_SIZE", unset},
                   {"PMI_RANK", unset},
                   {"OMPI_MCA_orte_enable_recovery", unset}});
    CHECK(launcher_size() == 1);
    CHECK(launcher_rank() == 0);
    CHECK_FALSE(launcher_is_openmpi());
    CHECK_FALSE(launcher_recovery());
}

TEST_CASE("study: OpenMPI's and PMI's variables give the world size and rank") {
    SECTION("OpenMPI") {
        const Env env({{"OMPI_COMM_WORLD_SIZE", "4"},
                       {"OMPI_COMM_WORLD_RANK", "3"},
                       {"PMI_SIZE", unset},
                       {"PMI_RANK", unset}});
        CHECK(launcher_size() == 4);
        CHECK(launcher_rank() == 3);
        CHECK(launcher_is_openmpi());
    }
    SECTION("PMI (MPICH's hydra, Slurm's srun)") {
        const Env env({{"OMPI_COMM_WORLD_SIZE", unset},
                       {"OMPI_COMM_WORLD_RANK", unset},
                       {"PMI_SIZE", "8"},
                       {"PMI_RANK", "5"}});
        CHECK(launcher_size() == 8);
        CHECK(launcher_rank() == 5);
        CHECK_FALSE(launcher_is_openmpi());
    }
    SECTION("an empty variable does not count") {
        const Env env({{"OMPI_COMM_WORLD_SIZE", ""},
                       {"OMPI_COMM_WORLD_RANK", ""},
                       {"PMI_SIZE", "2"},
                       {"PMI_RANK", "1"}});
        CHECK(launcher_size() == 2);
        CHECK(launcher_rank() == 1);
        CHECK_FALSE(launcher_is_openmpi());
    }
}

TEST_CASE("study: mpirun --enable-recovery is seen in OMPI_MCA_orte_enable_recovery") {
    for (const char* yes : {"1", "true", "TRUE", "yes", "on", "enabled"}) {
        const Env env({{"OMPI_MCA_orte_enable_recovery", std::string(yes)}});
        CHECK(launcher_recovery());
    }
    for (const char* no : {"0", "false", "no", "", "off"}) {
        const Env env({{"OMPI_MCA_orte_enable_recovery", std::string(no)}});
        CHECK_FALSE(launcher_recovery());
    }
    const Env env({{"OMPI_MCA_orte_enable_recovery", unset}});
    CHECK_FALSE(launcher_recovery());
}
