// The analysis subcommands of the `study` front end (study/cli/main.cpp dispatches to them):
//   study analyze [DIR] [options]   analyse a study folder into DIR/analysis/
//   study eta [--gamma-n G...] [--r1 R --r2 R --v V] [--wall]   eta three ways
// argv[0] is the subcommand name. Return 0 on success, 1 on a failure (e.g. a figure gnuplot
// could not render); bad input throws gs::InputError (exit status 2 in main), including
// Boost.program_options errors, which are rethrown as gs::InputError.
#pragma once

namespace gs::analysis {

int analyze_command(int argc, char** argv);
int eta_command(int argc, char** argv);

} // namespace gs::analysis
