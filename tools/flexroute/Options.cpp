#include "Options.h"

#include <iostream>

#include "Commands.h"

namespace flexroute::cli
{
    namespace po = boost::program_options;

    std::optional<po::variables_map> parseOptions(const std::string &command, const std::string &synopsis,
                                                  const po::options_description &options,
                                                  const po::positional_options_description &positional,
                                                  const std::vector<std::string> &args, int &exitStatus)
    {
        po::options_description all(options);
        all.add_options()("help,h", "print this help");
        po::variables_map variables;
        try
        {
            po::store(po::command_line_parser(args).options(all).positional(positional).run(), variables);
            if (variables.count("help"))
            {
                std::cout << "usage: flexroute " << command << " " << synopsis << "\n\n" << all << "\n";
                exitStatus = 0;
                return std::nullopt;
            }
            po::notify(variables);
        }
        catch (const po::error &error)
        {
            std::cerr << "flexroute " << command << ": " << error.what() << "\nusage: flexroute " << command << " "
                      << synopsis << "  (--help for details)\n";
            exitStatus = kInvalidInput;
            return std::nullopt;
        }
        return variables;
    }
}  // namespace flexroute::cli
