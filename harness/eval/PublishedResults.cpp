#include "harness/eval/PublishedResults.h"

#include <algorithm>
#include <set>

#include "harness/common/Error.h"
#include "harness/common/JsonFile.h"
#include "harness/common/JsonReader.h"
#include "harness/eval/ExperimentEvaluation.h"

namespace rgbdbench::harness {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kFormat = "rgbdbench-published/1";

PublishedScore ParseScore(const std::string& text, const JsonObjectReader& reader) {
    if (text == "success_rate") return PublishedScore::kSuccessRate;
    if (text == "average_overlap") return PublishedScore::kAverageOverlap;
    if (text == "auc") return PublishedScore::kAuc;
    if (text == "precision") return PublishedScore::kPrecision;
    throw Error(reader.ErrorPrefix("score") + "'" + text +
                "' is not one of: success_rate, average_overlap, auc, precision");
}

double CheckedScore(const json& value, const std::string& where) {
    if (!value.is_number())
        throw Error(where + ": expected a number or null, found " + JsonTypeName(value));
    const double v = value.get<double>();
    if (!(v >= 0 && v <= 1)) throw Error(where + ": " + value.dump() + " is not a score in [0, 1]");
    return v;
}

PublishedRow ReadRow(JsonObjectReader reader, const std::vector<std::string>& categories,
                     const std::string& path) {
    PublishedRow row;
    row.tracker = reader.Required<std::string>("tracker");
    if (row.tracker.empty()) throw Error(reader.ErrorPrefix("tracker") + "must not be empty");
    if (const json* overall = reader.OptionalValue("overall"); overall && !overall->is_null())
        row.overall = CheckedScore(*overall, reader.Where() + ": " + reader.PathOf("overall"));
    if (const json* rank = reader.OptionalValue("average_rank"); rank && !rank->is_null()) {
        if (!rank->is_number() || !(rank->get<double>() >= 1))
            throw Error(reader.ErrorPrefix("average_rank") + "expected a number >= 1");
        row.average_rank = rank->get<double>();
    }
    // Cells in the order of the table's categories; null where the paper prints none.
    auto aligned = [&](const char* key) -> const json* {
        const json* values = reader.OptionalValue(key);
        if (values == nullptr) return nullptr;
        if (!values->is_array() || values->size() != categories.size())
            throw Error(reader.ErrorPrefix(key) + "expected an array of " +
                        std::to_string(categories.size()) + " values, one per category");
        return values;
    };
    if (const json* scores = aligned("scores")) {
        for (size_t c = 0; c < categories.size(); ++c) {
            if ((*scores)[c].is_null()) continue;
            row.per_category[categories[c]] = CheckedScore(
                (*scores)[c], reader.Where() + ": " + path + ".scores[" + std::to_string(c) + "]");
        }
    }
    if (const json* ranks = aligned("ranks")) {
        for (size_t c = 0; c < categories.size(); ++c) {
            const json& r = (*ranks)[c];
            if (r.is_null()) continue;
            if (!r.is_number_integer() || r.get<int>() < 1)
                throw Error(reader.Where() + ": " + path + ".ranks[" + std::to_string(c) +
                            "]: expected an integer >= 1 or null");
            row.per_category_rank[categories[c]] = r.get<int>();
        }
    }
    reader.Finish();
    return row;
}

PublishedTable ReadTable(JsonObjectReader reader, const std::string& source,
                         const std::string& path) {
    PublishedTable table;
    table.source = source;
    table.id = reader.Required<std::string>("id");
    if (table.id.empty() || table.id.find('#') != std::string::npos)
        throw Error(reader.ErrorPrefix("id") + "must be non-empty and contain no '#'");
    table.caption = reader.Required<std::string>("caption");
    table.profile = reader.Required<std::string>("profile");
    table.score = ParseScore(reader.Required<std::string>("score"), reader);
    table.data = reader.Required<std::string>("data");
    table.categories = reader.Optional<std::vector<std::string>>("categories", {});
    const std::set<std::string> unique(table.categories.begin(), table.categories.end());
    if (unique.size() != table.categories.size())
        throw Error(reader.ErrorPrefix("categories") + "names a category twice");
    const json& rows = reader.RequiredValue("rows");
    if (!rows.is_array() || rows.empty())
        throw Error(reader.ErrorPrefix("rows") + "expected a non-empty array");
    std::set<std::string> trackers;
    for (size_t i = 0; i < rows.size(); ++i) {
        const std::string row_path = path + ".rows[" + std::to_string(i) + "]";
        table.rows.push_back(ReadRow(JsonObjectReader(rows[i], reader.Where(), row_path),
                                     table.categories, row_path));
        if (!trackers.insert(table.rows.back().tracker).second)
            throw Error(reader.Where() + ": " + row_path + ".tracker: '" +
                        table.rows.back().tracker + "' appears twice in table '" + table.id + "'");
    }
    reader.Finish();
    return table;
}

double& ScoreField(metrics::Scores& scores, PublishedScore score) {
    switch (score) {
        case PublishedScore::kSuccessRate: return scores.success_rate;
        case PublishedScore::kAverageOverlap: return scores.average_overlap;
        case PublishedScore::kAuc: return scores.auc;
        case PublishedScore::kPrecision: return scores.precision;
    }
    return scores.success_rate;
}

}  // namespace

PublishedReference ParsePublishedReference(const std::string& text) {
    const size_t hash = text.rfind('#');
    if (hash == std::string::npos || hash == 0 || hash + 1 == text.size())
        throw Error("published numbers '" + text +
                    "': expected FILE#TABLE, e.g. configs/published/otr_cvpr2019.json#ptb_table1");
    return PublishedReference{text.substr(0, hash), text.substr(hash + 1)};
}

std::vector<PublishedTable> ReadPublishedTables(const fs::path& file) {
    const json document = ReadJsonFile(file, "published-results file");
    JsonObjectReader reader(document, file.string(), "");
    const std::string format = reader.Required<std::string>("format");
    if (format != kFormat)
        throw Error(reader.ErrorPrefix("format") + "'" + format + "' is not '" + kFormat + "'");
    const std::string source = reader.Required<std::string>("source");
    const json& tables = reader.RequiredValue("tables");
    if (!tables.is_array() || tables.empty())
        throw Error(reader.ErrorPrefix("tables") + "expected a non-empty array");
    std::vector<PublishedTable> out;
    std::set<std::string> ids;
    for (size_t i = 0; i < tables.size(); ++i) {
        const std::string path = "tables[" + std::to_string(i) + "]";
        out.push_back(ReadTable(JsonObjectReader(tables[i], file.string(), path), source, path));
        if (!ids.insert(out.back().id).second)
            throw Error(file.string() + ": " + path + ".id: '" + out.back().id + "' appears twice");
    }
    reader.Finish();
    return out;
}

PublishedTable ReadPublishedTable(const PublishedReference& reference) {
    std::vector<PublishedTable> tables = ReadPublishedTables(reference.file);
    std::string known;
    for (PublishedTable& table : tables) {
        if (table.id == reference.table) return std::move(table);
        known += (known.empty() ? "" : ", ") + table.id;
    }
    throw Error(reference.file.string() + ": no table '" + reference.table + "' (tables: " + known +
                ")");
}

void AddPublishedTable(ExperimentEvaluation& experiment, const PublishedTable& table) {
    const std::string what = "'" + table.id + "' (" + table.source + ", " + table.caption + ")";
    const auto profile =
        std::find_if(experiment.profiles.begin(), experiment.profiles.end(),
                     [&](const ProfileEvaluation& p) { return p.profile.name == table.profile; });
    if (profile == experiment.profiles.end()) {
        experiment.notes.push_back("Published table " + what + " is for profile '" + table.profile +
                                   "', which this report does not compute: left out.");
        return;
    }
    for (const PublishedRow& row : table.rows) {
        VariantEvaluation variant;
        variant.variant = row.tracker;
        variant.published = true;
        if (row.overall) ScoreField(variant.evaluation.overall, table.score) = *row.overall;
        for (const auto& [category, value] : row.per_category)
            ScoreField(variant.evaluation.per_category[category], table.score) = value;
        profile->variants.push_back(std::move(variant));
    }
    if (experiment.categories.empty()) experiment.categories = table.categories;
    experiment.notes.push_back(std::string("Rows marked ") + kPublishedMarker + " in the '" +
                               table.profile + "' tables: published table " + what +
                               ", computed on " + table.data +
                               ". Their ranks are recomputed over the rows shown.");
}

}  // namespace rgbdbench::harness
