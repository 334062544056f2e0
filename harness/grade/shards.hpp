#pragma once
// A class over many machines and the class-level files of a grade.
//
// `--shard K/N` grades the submissions whose index in the sorted folder listing
// is K-1 modulo N: each shard's share differs by at most one submission from
// the others' whatever the names are (a hash of the name can leave one
// machine with twice the work on a small class), and the listing is the same
// on every machine that has the same checkout of the class. That it really
// was the same is checked by the merge: every shard records the whole
// listing, and shards that saw different ones are refused, as are a missing,
// repeated or foreign shard.
//
// Every grade writes OUT/grade.json (the class record: the task, the shard,
// the whole listing, each graded submission's result with its cases), from
// which the merge rebuilds what one run would have written: summary.csv in
// the listing's order, grade.json, index.html, and each submission's folder.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "check/submission.hpp"
#include "grade/grade_result.hpp"
#include "report/course_file.hpp"

namespace glint {

struct ShardSpec {
    size_t index = 1, count = 1;  // 1 <= index <= count
};

// "K/N" with 1 <= K <= N <= 10000; InputError otherwise ("0/2", "3/2", "1/0", "a/b").
ShardSpec parse_shard_spec(std::string_view text);

// The shard's submissions, in their order.
std::vector<Submission> shard_of(const std::vector<Submission>& all, ShardSpec shard);

// Each result's points and the task's total by the course file; a submission
// whose cases did not run (rejected, input error, ...) earns 0 of the total.
void apply_course(std::vector<GradeResult>& results, const CourseFile& course, std::string_view task);

struct ClassRecord {
    std::string task;
    std::optional<ShardSpec> shard;   // none: the whole class (one run, or a merge)
    std::vector<std::string> listing; // every submission folder of DIR, in order (raw bytes)
    std::string course;               // the course file's text digest, "" without one
    std::vector<GradeResult> results; // the graded ones, in listing order
};

// grade.json's text; folder names as hex, so any byte survives.
std::string class_record_json(const ClassRecord& record);
// InputError naming the file when it is not a grade.json glint wrote.
ClassRecord read_class_record(const std::filesystem::path& file);

// A stable digest (FNV-1a 64, hex) of a course file's text: shards graded with different ones are not merged.
std::string course_digest(std::string_view text);

// OUT/summary.csv, OUT/grade.json, OUT/index.html (links to the per-submission
// reports that exist under OUT).
void write_class_files(const std::filesystem::path& out, const ClassRecord& record);

// Merges shard outputs into `out` (created; must not be one of them or inside
// one): checks the shards belong together, copies each submission's folder,
// writes the class files. Returns the merged record.
ClassRecord merge_shards(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out);

}  // namespace glint
