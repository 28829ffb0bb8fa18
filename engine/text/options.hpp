// The command line of every `study` subcommand: one wrapper around Boost.program_options, so that
// every command refuses a bad option the same way. Header only: gs_scene (engine/text) does not
// link Boost.program_options; the analysis and study libraries, which call this, do.
#pragma once

#include <boost/program_options.hpp>

#include <string>

#include "engine/core/errors.hpp"

namespace gs::text {

/// Parses argv (argv[0] the subcommand's name) against `opts` and `pos`. With --help given the
/// options are stored but not notified (so required options and the notifiers do not fire on a
/// help request). A malformed, unknown, repeated or missing option is an InputError
/// "<what> (see 'study <command> --help')" (exit status 2 in the command's caller).
inline boost::program_options::variables_map
parse_options(int argc, char** argv, const boost::program_options::options_description& opts,
              const boost::program_options::positional_options_description& pos,
              const std::string& command) {
    namespace po = boost::program_options;
    po::variables_map vm;
    try {
        po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), vm);
        if (!vm.count("help")) po::notify(vm);
    } catch (const po::error& e) {
        throw InputError(std::string(e.what()) + " (see 'study " + command + " --help')");
    }
    return vm;
}

} // namespace gs::text
