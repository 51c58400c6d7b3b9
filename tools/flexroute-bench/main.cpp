// flexroute-bench: the former benchmark program, now an alias of `flexroute bench` (same arguments).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "../flexroute/Commands.h"

int main(int argc, char **argv)
{
    try
    {
        return flexroute::cli::runBench(std::vector<std::string>(argv + 1, argv + argc));
    }
    catch (const std::exception &error)
    {
        std::fprintf(stderr, "flexroute-bench: internal error: %s\n", error.what());
        return flexroute::cli::kInternalError;
    }
}
