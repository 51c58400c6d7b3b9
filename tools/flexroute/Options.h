#ifndef FLEXROUTE_TOOLS_OPTIONS_H
#define FLEXROUTE_TOOLS_OPTIONS_H

#include <optional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

namespace flexroute::cli
{
    /** \brief Parses a subcommand's arguments. Returns the variables map, or nullopt after printing
        help (\e exitStatus = 0) or a usage error (\e exitStatus = 2) to the right stream. */
    std::optional<boost::program_options::variables_map>
    parseOptions(const std::string &command, const std::string &synopsis,
                 const boost::program_options::options_description &options,
                 const boost::program_options::positional_options_description &positional,
                 const std::vector<std::string> &args, int &exitStatus);
}  // namespace flexroute::cli

#endif
