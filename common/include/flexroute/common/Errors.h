#ifndef FLEXROUTE_COMMON_ERRORS_H
#define FLEXROUTE_COMMON_ERRORS_H

#include <stdexcept>
#include <string>

namespace flexroute
{
    /** \brief Thrown when an argument breaks a documented precondition (zero or non-finite direction,
        non-positive radius, radius below the minimum, negative length...). The message names the
        offending value. Derives from std::invalid_argument, hence from std::logic_error. */
    class InvalidArgument : public std::invalid_argument
    {
    public:
        using std::invalid_argument::invalid_argument;
    };

    /** \brief Thrown by a computation that stopped because its caller asked it to (a raised
        cancellation flag, e.g. Ctrl-C): nothing it would have returned exists. */
    class Cancelled : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /** \brief Formats a double for error messages with enough digits to tell values apart. */
    std::string formatNumber(double value);
}  // namespace flexroute

#endif
