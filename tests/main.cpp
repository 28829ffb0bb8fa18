// Catch2 v2 entry point shared by the test executables. A test that made an HDF5 close fail (a
// write refused by a file size limit) ends without exit-time destructors, as the study binary
// does: HDF5's termination would crash on the half-closed file (engine/io/h5file.hpp).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "engine/io/h5file.hpp"

int main(int argc, char* argv[]) {
    const int result = Catch::Session().run(argc, argv);
    if (gs::engine::io::hdf5_close_failed()) {
        std::cout.flush();
        std::cerr.flush();
        std::fflush(nullptr);
        std::_Exit(result);
    }
    return result;
}
