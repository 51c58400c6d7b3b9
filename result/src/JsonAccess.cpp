#include "JsonAccess.h"

#include <cmath>
#include <limits>

#include "flexroute/common/Errors.h"

namespace flexroute::detail
{
    std::string joinKey(const std::string &path, const std::string &key)
    {
        return path.empty() ? key : path + "." + key;
    }

    const nlohmann::json &member(const nlohmann::json &object, const std::string &key, const std::string &path)
    {
        if (!object.is_object())
            throw InvalidArgument(path.empty() ? std::string("route: not a JSON object") : path + ": not an object");
        const auto found = object.find(key);
        if (found == object.end())
            throw InvalidArgument(joinKey(path, key) + ": missing");
        return *found;
    }

    double numberAt(const nlohmann::json &object, const std::string &key, const std::string &path)
    {
        const nlohmann::json &value = member(object, key, path);
        if (!value.is_number() || !std::isfinite(value.get<double>()))
            throw InvalidArgument(joinKey(path, key) + ": must be a finite number, got " + value.dump());
        return value.get<double>();
    }

    double numberOrInfAt(const nlohmann::json &object, const std::string &key, const std::string &path)
    {
        const nlohmann::json &value = member(object, key, path);
        if (value.is_null())
            return std::numeric_limits<double>::infinity();
        if (!value.is_number() || std::isnan(value.get<double>()))
            throw InvalidArgument(joinKey(path, key) + ": must be a number or null, got " + value.dump());
        return value.get<double>();
    }

    Eigen::Vector3d vectorAt(const nlohmann::json &object, const std::string &key, const std::string &path)
    {
        const nlohmann::json &value = member(object, key, path);
        if (!value.is_array() || value.size() != 3)
            throw InvalidArgument(joinKey(path, key) + ": must be [x, y, z], got " + value.dump());
        Eigen::Vector3d v;
        for (int i = 0; i < 3; ++i)
        {
            const nlohmann::json &c = value[static_cast<std::size_t>(i)];
            if (!c.is_number() || !std::isfinite(c.get<double>()))
                throw InvalidArgument(joinKey(path, key) + ": must hold finite numbers, got " + value.dump());
            v[i] = c.get<double>();
        }
        return v;
    }

    const nlohmann::json &arrayAt(const nlohmann::json &object, const std::string &key, const std::string &path)
    {
        const nlohmann::json &value = member(object, key, path);
        if (!value.is_array())
            throw InvalidArgument(joinKey(path, key) + ": must be an array");
        return value;
    }
}  // namespace flexroute::detail
