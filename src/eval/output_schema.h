// The output files' schemas, declared once: each file SwarmNav writes for users (eval JSON, Table II/III
// JSON and CSV, rollout-table CSV, a rollout's metrics.json, trajectories.csv and events.csv) carries
// its schema id and version — JSON as "schema" / "schema_version" members, CSV as a first line
// "# schema <id> <version>" — and every field is listed here with its unit and meaning. `swarmnav
// schemas` prints the reference (README.md "Output files" is that output) and `swarmnav schemas --check
// FILE` tells whether a file has exactly the declared fields.
#pragma once

#include <string>
#include <vector>

namespace swarmnav {

struct OutputField {
  std::string path;  // JSON: "failures.robot", "per_trial[].status"; CSV: the column name
  std::string unit;  // "m", "s", "m/s", "" (dimensionless, a count, a name)
  std::string doc;
  bool optional = false;  // JSON: a member present only in some files (its doc says when)
};

struct OutputSchema {
  std::string id;          // "swarmnav.eval"
  int version = 1;
  std::string format;      // "json" | "csv"
  std::string files;       // which files carry it and which command writes them
  std::vector<OutputField> fields;  // JSON: every member path (the schema members included); CSV: columns in order
};

const std::vector<OutputSchema>& OutputSchemas();
// The schema with this id; std::logic_error for an undeclared id (a writer's programming error).
const OutputSchema& FindOutputSchema(const std::string& id);

// A table's JSON file: {"schema": id, "schema_version": v, "results": [each of `results`, a JSON text]}.
std::string ResultsJson(const std::string& id, const std::vector<std::string>& results);

// The CSV schema line, "# schema swarmnav.rollout.events 1\n".
std::string CsvSchemaLine(const std::string& id);

// The CSV header line of a csv schema, its declared columns in order: "time,agent,event\n".
std::string CsvHeader(const std::string& id);

// The reference as Markdown: one section per schema, a table of its fields.
std::string OutputSchemasMarkdown();

// The differences between a file's fields and its declared schema (read from the file: the JSON's
// "schema" member, the CSV's schema line): "missing per_trial[].status", "undeclared foo"; empty when
// they agree. Arrays are checked element by element (each element must have the declared members).
// Throws InputError naming `source` for a file that is not JSON or CSV with a known schema.
std::vector<std::string> CheckOutputFile(const std::string& text, const std::string& source);

}  // namespace swarmnav
