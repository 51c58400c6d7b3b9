// Internal: typed access to route.json values with messages that name the key path.
#ifndef FLEXROUTE_RESULT_JSONACCESS_H
#define FLEXROUTE_RESULT_JSONACCESS_H

#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace flexroute::detail
{
    /** \brief object[key]; throws InvalidArgument "<path>.<key>: missing" when absent or \e object is not an object. */
    const nlohmann::json &member(const nlohmann::json &object, const std::string &key, const std::string &path);
    /** \brief A finite number at object[key]. */
    double numberAt(const nlohmann::json &object, const std::string &key, const std::string &path);
    /** \brief A number or null (+inf) at object[key]. */
    double numberOrInfAt(const nlohmann::json &object, const std::string &key, const std::string &path);
    /** \brief A finite [x, y, z] at object[key]. */
    Eigen::Vector3d vectorAt(const nlohmann::json &object, const std::string &key, const std::string &path);
    /** \brief An array at object[key]. */
    const nlohmann::json &arrayAt(const nlohmann::json &object, const std::string &key, const std::string &path);
    /** \brief "path.key" (or "key" when path is empty). */
    std::string joinKey(const std::string &path, const std::string &key);
}  // namespace flexroute::detail

#endif
