// Status list, thread-local errors, versions and the log callback of the C API.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "porebed/porebed.h"

namespace {

TEST(Status, EveryCodeHasANameAndAString) {
  const pb_status codes[] = {PB_OK, PB_ERR_INVALID_ARGUMENT, PB_ERR_NULL_POINTER,
                             PB_ERR_OUT_OF_RANGE, PB_ERR_BUFFER_TOO_SMALL, PB_ERR_OUT_OF_MEMORY,
                             PB_ERR_IO, PB_ERR_PARSE, PB_ERR_NOT_CONVERGED, PB_ERR_CANCELLED,
                             PB_ERR_UNSUPPORTED, PB_ERR_INVALID_HANDLE, PB_ERR_NUMERICAL,
                             PB_ERR_RESOURCE_LIMIT, PB_ERR_INTERNAL};
  for (pb_status s : codes) {
    EXPECT_EQ(std::strncmp(pb_status_name(s), "PB_", 3), 0);
    EXPECT_GT(std::strlen(pb_status_string(s)), 3u);
  }
  EXPECT_STREQ(pb_status_name(PB_ERR_OUT_OF_RANGE), "PB_ERR_OUT_OF_RANGE");
  EXPECT_STREQ(pb_status_name(static_cast<pb_status>(12345)), "PB_UNKNOWN_STATUS");
  EXPECT_STREQ(pb_status_string(static_cast<pb_status>(-1)), "unknown status code");
}

TEST(Version, RunningLibraryMatchesTheHeader) {
  int32_t major = -1, minor = -1, patch = -1;
  ASSERT_EQ(pb_version(&major, &minor, &patch), PB_OK);
  EXPECT_EQ(major, PB_VERSION_MAJOR);
  EXPECT_EQ(minor, PB_VERSION_MINOR);
  EXPECT_EQ(patch, PB_VERSION_PATCH);
  EXPECT_EQ(pb_version(nullptr, nullptr, nullptr), PB_OK);
  EXPECT_STREQ(pb_version_string(), PB_VERSION_STRING);
  EXPECT_EQ(pb_abi_version(), PB_ABI_VERSION);
  EXPECT_NE(std::string(pb_build_info()).find(PB_VERSION_STRING), std::string::npos);
}

TEST(LastError, IsThreadLocalAndClearable) {
  pb_clear_error();
  pb_psd* psd = nullptr;
  ASSERT_EQ(pb_psd_create_gaussian(-1, 0, 101, 10000, PB_COUNTS_FLOOR, 0, &psd),
            PB_ERR_OUT_OF_RANGE);
  const std::string main_error = pb_last_error();
  EXPECT_NE(main_error.find("d_mean"), std::string::npos);
  std::string other_thread_error = "unset";
  std::thread([&] {
    other_thread_error = pb_last_error();  // nothing failed on this thread
    pb_psd* p = nullptr;
    pb_psd_create_gaussian(6e-3, -1, 101, 10000, PB_COUNTS_FLOOR, 0, &p);
  }).join();
  EXPECT_EQ(other_thread_error, "");
  EXPECT_EQ(pb_last_error(), main_error);  // the other thread's failure did not leak here
  pb_clear_error();
  EXPECT_STREQ(pb_last_error(), "");
}

struct LogRecord {
  std::vector<int> levels;
  std::vector<std::string> messages;
};

void record(void* user, int32_t level, const char* message) {
  auto* log = static_cast<LogRecord*>(user);
  log->levels.push_back(level);
  log->messages.emplace_back(message);
}

TEST(Log, CallbackSeesErrorsAndInfoAboveItsLevel) {
  LogRecord log;
  ASSERT_EQ(pb_set_log_callback(record, &log, PB_LOG_INFO), PB_OK);
  pb_psd* psd = nullptr;
  EXPECT_EQ(pb_psd_create_gaussian(6e-3, 0.1e-3, 0, 10000, PB_COUNTS_FLOOR, 0, &psd),
            PB_ERR_OUT_OF_RANGE);
  ASSERT_EQ(pb_psd_create_gaussian(6e-3, 0.1e-3, 101, 10000, PB_COUNTS_FLOOR, 0, &psd), PB_OK);
  pb_psd_destroy(psd);
  ASSERT_EQ(log.levels.size(), 2u);
  EXPECT_EQ(log.levels[0], PB_LOG_ERROR);
  EXPECT_NE(log.messages[0].find("n_fractions = 0"), std::string::npos);
  EXPECT_EQ(log.levels[1], PB_LOG_INFO);  // the floored total is below N
  EXPECT_NE(log.messages[1].find("9951 of the 10000"), std::string::npos) << log.messages[1];

  EXPECT_EQ(pb_set_log_callback(record, &log, 7), PB_ERR_OUT_OF_RANGE);
  EXPECT_NE(std::string(pb_last_error()).find("min_level"), std::string::npos);
  ASSERT_EQ(pb_set_log_callback(nullptr, nullptr, PB_LOG_ERROR), PB_OK);
  pb_psd_create_gaussian(-1, 0, 101, 1, PB_COUNTS_FLOOR, 0, &psd);
  EXPECT_EQ(log.levels.size(), 3u);  // the rejected set_log_callback call was logged, then none
}

TEST(MemoryLimit, RefusesOversizedRequestsUpFrontAndIsConfigurable) {
  const int64_t initial = pb_memory_limit();
  EXPECT_GE(initial, int64_t{1} << 20);
  // N = 10^9 spheres under the default limit: refused at once (64 GB as a bed), nothing allocated.
  pb_psd* huge = nullptr;
  ASSERT_EQ(pb_psd_create_gaussian(6.072e-3, 0.1e-3, 101, 1000000000, PB_COUNTS_FLOOR, 0, &huge), PB_OK);
  pb_bed* bed = nullptr;
  EXPECT_EQ(pb_bed_create_from_distribution(huge, 0.413, &bed), PB_ERR_RESOURCE_LIMIT);
  EXPECT_EQ(bed, nullptr);
  EXPECT_NE(std::string(pb_last_error()).find("memory limit"), std::string::npos) << pb_last_error();
  // (Above the fixed cap of 10^8 spheres the size itself is out of range.)
  EXPECT_EQ(pb_bed_create_from_arrays(1000000000, nullptr, nullptr, 1, 1, 1, 0, &bed), PB_ERR_OUT_OF_RANGE);

  // A tight limit refuses what normally fits, and names the way out.
  ASSERT_EQ(pb_set_memory_limit(int64_t{1} << 20), PB_OK);
  EXPECT_EQ(pb_memory_limit(), int64_t{1} << 20);
  pb_psd* psd = nullptr;
  ASSERT_EQ(pb_psd_create_gaussian(6.072e-3, 0.1e-3, 101, 100000, PB_COUNTS_FLOOR, 0, &psd), PB_OK);
  EXPECT_EQ(pb_bed_create_from_distribution(psd, 0.413, &bed), PB_ERR_RESOURCE_LIMIT);
  const std::string text = pb_last_error();
  EXPECT_NE(text.find("pb_bed_create_from_distribution: a bed of"), std::string::npos) << text;
  EXPECT_NE(text.find("pb_set_memory_limit"), std::string::npos) << text;
  EXPECT_NE(text.find("PB_MEMORY_LIMIT"), std::string::npos) << text;
  // Checked before the arrays are even looked at.
  EXPECT_EQ(pb_bed_create_from_arrays(50000, nullptr, nullptr, 1, 1, 1, 0, &bed), PB_ERR_RESOURCE_LIMIT);

  // Out of range: unchanged.
  EXPECT_EQ(pb_set_memory_limit(1000), PB_ERR_OUT_OF_RANGE);
  EXPECT_NE(std::string(pb_last_error()).find("bytes = 1000 is out of range"), std::string::npos);
  EXPECT_EQ(pb_set_memory_limit(-1), PB_ERR_OUT_OF_RANGE);
  EXPECT_EQ(pb_set_memory_limit((int64_t{1} << 50) + 1), PB_ERR_OUT_OF_RANGE);
  EXPECT_EQ(pb_memory_limit(), int64_t{1} << 20);

  // 0 restores the default, which reads PB_MEMORY_LIMIT (with a suffix) when it is valid.
  ASSERT_EQ(setenv("PB_MEMORY_LIMIT", "64M", 1), 0);
  ASSERT_EQ(pb_set_memory_limit(0), PB_OK);
  EXPECT_EQ(pb_memory_limit(), int64_t{64} << 20);
  ASSERT_EQ(setenv("PB_MEMORY_LIMIT", "lots", 1), 0);  // invalid: ignored
  ASSERT_EQ(pb_set_memory_limit(0), PB_OK);
  ASSERT_EQ(unsetenv("PB_MEMORY_LIMIT"), 0);
  const int64_t physical_default = pb_memory_limit();
  ASSERT_EQ(pb_set_memory_limit(0), PB_OK);
  EXPECT_EQ(pb_memory_limit(), physical_default);
  ASSERT_EQ(pb_bed_create_from_distribution(psd, 0.413, &bed), PB_OK);
  pb_bed_destroy(bed);
  pb_psd_destroy(psd);
  pb_psd_destroy(huge);
  if (getenv("PB_MEMORY_LIMIT") == nullptr) EXPECT_EQ(initial, physical_default);
}

}  // namespace
