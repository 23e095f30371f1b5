#include "harness/results/BoxJson.h"

#include <cstdint>

#include "harness/common/Error.h"

namespace rgbdbench::harness {

using nlohmann::json;

json BoxesToJson(const std::vector<metrics::MaybeBox>& boxes) {
    json array = json::array();
    for (const auto& box : boxes)
        array.push_back(box ? json::array({box->x, box->y, box->w, box->h}) : json(nullptr));
    return array;
}

std::vector<metrics::MaybeBox> BoxesFromJson(const json& array, const std::string& where) {
    if (!array.is_array()) throw Error(where + ": expected an array of boxes");
    std::vector<metrics::MaybeBox> boxes;
    boxes.reserve(array.size());
    for (size_t i = 0; i < array.size(); ++i) {
        const json& b = array[i];
        if (b.is_null()) {
            boxes.emplace_back(std::nullopt);
        } else if (b.is_array() && b.size() == 4 && b[0].is_number() && b[1].is_number() &&
                   b[2].is_number() && b[3].is_number()) {
            const metrics::Box box{b[0].get<double>(), b[1].get<double>(), b[2].get<double>(),
                                   b[3].get<double>()};
            if (!metrics::IsWithinRange(box))
                throw Error(where + "[" + std::to_string(i) + "]: " + b.dump() +
                            " has a coordinate beyond the range of a box (+-1e9 px)");
            boxes.emplace_back(box);
        } else {
            throw Error(where + "[" + std::to_string(i) + "]: must be null or [x, y, w, h]");
        }
    }
    return boxes;
}

int IntegerFromJson(const json& value, const std::string& where, int minimum, int maximum) {
    if (!value.is_number_integer()) throw Error(where + ": expected an integer");
    const bool in_range =
        value.is_number_unsigned()
            ? value.get<std::uint64_t>() <= static_cast<std::uint64_t>(maximum)
            : value.get<std::int64_t>() >= minimum && value.get<std::int64_t>() <= maximum;
    if (!in_range)
        throw Error(where + ": " + value.dump() + " is outside [" + std::to_string(minimum) + ", " +
                    std::to_string(maximum) + "]");
    return static_cast<int>(value.get<std::int64_t>());
}

}  // namespace rgbdbench::harness
