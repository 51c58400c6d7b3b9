#include "flexroute/outputs/ClearanceProfiles.h"

#include <cstdio>
#include <sstream>

namespace flexroute
{
    namespace
    {
        // Round-trip precision so a reader gets the values bit for bit; "inf" for +inf clearances.
        std::string number(double value)
        {
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%.17g", value);
            return buffer;
        }

        std::string cell(const std::vector<ProfilePoint> &profile, std::size_t i, bool arcLength)
        {
            if (i >= profile.size())
                return "";
            return number(arcLength ? profile[i].s : profile[i].clearance);
        }
    }  // namespace

    std::string clearanceProfilesCsv(const RoutingLoopResult &result)
    {
        std::ostringstream out;
        out << "node,s_nominal,q0,s_q,q,s_refined,q_star\n";
        if (!result.refined)
            return out.str();
        const std::size_t rows = result.nominalProfile.size();
        for (std::size_t i = 0; i < rows; ++i)
            out << i << ',' << cell(result.nominalProfile, i, true) << ',' << cell(result.nominalProfile, i, false)
                << ',' << cell(result.before.nodeProfile, i, true) << ',' << cell(result.before.nodeProfile, i, false)
                << ',' << cell(result.after.nodeProfile, i, true) << ',' << cell(result.after.nodeProfile, i, false)
                << '\n';
        return out.str();
    }

    std::string feedbackProfilesCsv(const RoutingLoopResult &result)
    {
        std::ostringstream out;
        out << "iteration,w_length,w_clearance,w_bend,node,s,clearance\n";
        for (const LoopIteration &iteration : result.iterations)
            for (std::size_t i = 0; i < iteration.profile.size(); ++i)
                out << iteration.index << ',' << number(iteration.weights.length) << ','
                    << number(iteration.weights.clearance) << ',' << number(iteration.weights.bend) << ',' << i << ','
                    << number(iteration.profile[i].s) << ',' << number(iteration.profile[i].clearance) << '\n';
        return out.str();
    }
}  // namespace flexroute
