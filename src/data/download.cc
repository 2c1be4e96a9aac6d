#include "src/data/download.h"

#include <curl/curl.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

#include "src/data/data_paths.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Once per process, never cleaned up: curl_global_cleanup from a static destructor runs after
// OpenSSL's own exit handlers and crashes the process on its way out.
void initCurl() {
  static const bool once = curl_global_init(CURL_GLOBAL_DEFAULT) == CURLE_OK;
  if (!once) throw Error("libcurl could not be initialised");
}

std::string clock(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = static_cast<long>(s + 0.5);
  char b[32];
  std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  return b;
}

struct Transfer {
  std::FILE* out = nullptr;
  int write_errno = 0;
  long long offset = 0;   // bytes already in the .part file when this attempt started
  long long written = 0;  // bytes written by this attempt
  const DownloadOptions* o = nullptr;
  Clock::time_point start = Clock::now(), last_line = Clock::now();
  bool drew = false;
};

size_t onData(char* p, size_t size, size_t n, void* user) {
  auto* t = static_cast<Transfer*>(user);
  const size_t bytes = size * n;
  if (std::fwrite(p, 1, bytes, t->out) != bytes || std::fflush(t->out) != 0) {
    t->write_errno = errno ? errno : EIO;
    return 0;  // curl stops with CURLE_WRITE_ERROR
  }
  t->written += static_cast<long long>(bytes);
  return bytes;
}

int onProgress(void* user, curl_off_t total, curl_off_t now, curl_off_t, curl_off_t) {
  auto* t = static_cast<Transfer*>(user);
  if (t->o->quiet) return 0;
  const auto tnow = Clock::now();
  const double since = std::chrono::duration<double>(tnow - t->last_line).count();
  if (since < (t->o->terminal ? 0.25 : 5.0)) return 0;
  t->last_line = tnow;
  const double elapsed = std::chrono::duration<double>(tnow - t->start).count();
  const double rate = elapsed > 0 ? static_cast<double>(now) / elapsed : 0;
  const long long have = t->offset + now, all = total > 0 ? t->offset + total : 0;
  std::string line = "  " + t->o->label + "  " + humanBytes(static_cast<double>(have));
  if (all > 0) line += " / " + humanBytes(static_cast<double>(all)) + " (" + fixed(100.0 * have / all, 0) + " %)";
  line += "  " + humanBytes(rate) + "/s";
  if (all > 0 && rate > 0) line += "  ETA " + clock(static_cast<double>(all - have) / rate);
  if (t->o->terminal) {
    std::fprintf(stderr, "\r%-100s", line.c_str());
    t->drew = true;
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
  return 0;
}

bool retryable(CURLcode c) {
  switch (c) {
    case CURLE_COULDNT_RESOLVE_HOST:
    case CURLE_COULDNT_CONNECT:
    case CURLE_PARTIAL_FILE:
    case CURLE_RECV_ERROR:
    case CURLE_SEND_ERROR:
    case CURLE_OPERATION_TIMEDOUT:
    case CURLE_GOT_NOTHING:
    case CURLE_SSL_CONNECT_ERROR:
    case CURLE_HTTP2:
    case CURLE_HTTP2_STREAM:
      return true;
    default:
      return false;
  }
}

std::string freeSpace(const std::string& path) {
  std::error_code ec;
  const auto s = fs::space(fs::path(path).parent_path(), ec);
  return ec ? std::string("?") : humanBytes(static_cast<double>(s.available));
}
}  // namespace

std::string humanBytes(double bytes) {
  const char* unit[] = {"B", "kB", "MB", "GB", "TB"};
  int u = 0;
  while (bytes >= 1000 && u < 4) {
    bytes /= 1000;
    ++u;
  }
  return fixed(bytes, u == 0 ? 0 : 1) + " " + unit[u];
}

long long download(const std::string& url, const std::string& dest, const DownloadOptions& o) {
  initCurl();
  const std::string part = dest + ".part";
  fs::create_directories(fs::path(dest).parent_path());
  std::string last_problem;
  const auto deadline = Clock::now() + std::chrono::seconds(o.max_seconds);
  const std::string name = urlFileName(url);
  const bool html_expected = endsWith(name, ".html") || endsWith(name, ".htm");
  for (int attempt = 0; attempt <= o.retries; ++attempt) {
    const long left = static_cast<long>(std::chrono::duration_cast<std::chrono::seconds>(deadline - Clock::now()).count());
    if (left <= 0)
      throw Error("GET " + url + ": not done after " + std::to_string(o.max_seconds) + " s (BENCH_DATA_TIMEOUT): " + last_problem +
                  "; the partial file is kept and the next fetch resumes it");
    if (attempt > 0) {
      const double wait = std::min(60.0, o.backoff_seconds * std::pow(2.0, attempt - 1));
      if (!o.quiet)
        std::fprintf(stderr, "  %s: %s; retry %d of %d in %s s\n", o.label.c_str(), last_problem.c_str(), attempt, o.retries,
                     fixed(wait, wait < 10 ? 1 : 0).c_str());
      std::this_thread::sleep_for(std::chrono::duration<double>(wait));
    }
    std::error_code ec;
    const long long have = fs::exists(part, ec) ? static_cast<long long>(fs::file_size(part, ec)) : 0;
    Transfer t;
    t.o = &o;
    t.offset = have;
    t.out = std::fopen(part.c_str(), have > 0 ? "ab" : "wb");
    if (!t.out) throw Error("cannot write '" + part + "': " + std::strerror(errno));
    CURL* c = curl_easy_init();
    if (!c) {
      std::fclose(t.out);
      throw Error("libcurl could not start a transfer");
    }
    char err[CURL_ERROR_SIZE] = {0};
    curl_easy_setopt(c, CURLOPT_URL, url.c_str());
    curl_easy_setopt(c, CURLOPT_FOLLOWLOCATION, 1L);
    curl_easy_setopt(c, CURLOPT_MAXREDIRS, 10L);
    curl_easy_setopt(c, CURLOPT_FAILONERROR, 0L);
    curl_easy_setopt(c, CURLOPT_ERRORBUFFER, err);
    curl_easy_setopt(c, CURLOPT_WRITEFUNCTION, onData);
    curl_easy_setopt(c, CURLOPT_WRITEDATA, &t);
    curl_easy_setopt(c, CURLOPT_NOPROGRESS, 0L);
    curl_easy_setopt(c, CURLOPT_XFERINFOFUNCTION, onProgress);
    curl_easy_setopt(c, CURLOPT_XFERINFODATA, &t);
    // Slower than min_rate for stall_seconds: a stalled or trickling server, retried; and never
    // longer than what is left of the file's total time.
    curl_easy_setopt(c, CURLOPT_LOW_SPEED_LIMIT, std::max(1L, o.min_rate));
    curl_easy_setopt(c, CURLOPT_LOW_SPEED_TIME, o.stall_seconds);
    curl_easy_setopt(c, CURLOPT_TIMEOUT, std::max(1L, left));
    curl_easy_setopt(c, CURLOPT_CONNECTTIMEOUT, 30L);
    curl_easy_setopt(c, CURLOPT_USERAGENT, "slam-bench (bench data fetch)");
    if (have > 0) curl_easy_setopt(c, CURLOPT_RESUME_FROM_LARGE, static_cast<curl_off_t>(have));
    const CURLcode rc = curl_easy_perform(c);
    long status = 0;
    curl_easy_getinfo(c, CURLINFO_RESPONSE_CODE, &status);
    const bool is_http = startsWith(url, "http://") || startsWith(url, "https://");
    const char* ctype = nullptr;
    curl_easy_getinfo(c, CURLINFO_CONTENT_TYPE, &ctype);
    std::string type = ctype ? ctype : "";
    for (char& ch : type) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    const bool html = is_http && startsWith(type, "text/html");
    curl_easy_cleanup(c);
    std::fclose(t.out);
    if (t.drew) std::fprintf(stderr, "\n");
    if (t.write_errno) {
      fs::remove(part, ec);
      if (t.write_errno == ENOSPC || t.write_errno == EDQUOT)
        throw Error("disk full writing '" + part + "' (" + freeSpace(part) + " free after removing the partial file): " + url);
      throw Error("cannot write '" + part + "': " + std::strerror(t.write_errno));
    }
    if (rc == CURLE_OK && is_http && status == 416 && have > 0) {
      // The partial file is not a prefix of what the server has now (or is whole but unverifiable
      // here): start again from zero.
      fs::remove(part, ec);
      last_problem = "the server refused to resume (HTTP 416)";
      continue;
    }
    if (rc == CURLE_OK && is_http && status >= 400) {
      // An error page is not the file: whatever this attempt appended goes.
      if (t.written > 0) fs::resize_file(part, static_cast<std::uintmax_t>(have), ec);
      if (have == 0) fs::remove(part, ec);
      if (status >= 500 || status == 429 || status == 408) {
        last_problem = "HTTP " + std::to_string(status);
        continue;
      }
      if (status == 404 || status == 410) throw NotFound("GET " + url + ": HTTP " + std::to_string(status) + " (not found)");
      throw Error("GET " + url + ": HTTP " + std::to_string(status));
    }
    if (rc == CURLE_OK && html && !html_expected) {
      // A web page where a data file was asked for: an error, a login or a "moved" page served
      // with 200. Nothing of it is kept (the whole part file goes: it cannot be trusted either).
      fs::remove(part, ec);
      throw Error("GET " + url + ": the server answered with an HTML page (Content-Type " + clip(type) + ", HTTP " + std::to_string(status) +
                  "), not the file: an error or login page? nothing was kept");
    }
    if (rc == CURLE_RANGE_ERROR) {
      // The server does not resume (it would send the whole file again): start from zero.
      fs::remove(part, ec);
      last_problem = "the server does not resume downloads (no Range support)";
      continue;
    }
    if (rc == CURLE_FILE_COULDNT_READ_FILE || rc == CURLE_REMOTE_FILE_NOT_FOUND) {
      fs::remove(part, ec);
      throw NotFound("GET " + url + ": not found");
    }
    if (rc != CURLE_OK) {
      last_problem = std::string(err[0] ? err : curl_easy_strerror(rc));
      if (rc == CURLE_OPERATION_TIMEDOUT)
        last_problem += " (slower than " + std::to_string(o.min_rate) + " B/s for " + std::to_string(o.stall_seconds) +
                        " s, BENCH_DATA_MIN_RATE, or past the total time)";
      if (retryable(rc) || rc == CURLE_WRITE_ERROR) continue;
      throw Error("GET " + url + ": " + last_problem);
    }
    fs::rename(part, dest);
    return static_cast<long long>(fs::file_size(dest));
  }
  throw Error("GET " + url + ": " + last_problem + " (gave up after " + std::to_string(o.retries + 1) + " attempts; " +
              "the partial file is kept and the next fetch resumes it)");
}

long long remoteSize(const std::string& url, long timeout_seconds) {
  initCurl();
  CURL* c = curl_easy_init();
  if (!c) return -1;
  curl_easy_setopt(c, CURLOPT_URL, url.c_str());
  curl_easy_setopt(c, CURLOPT_NOBODY, 1L);
  curl_easy_setopt(c, CURLOPT_FOLLOWLOCATION, 1L);
  curl_easy_setopt(c, CURLOPT_TIMEOUT, timeout_seconds);
  curl_easy_setopt(c, CURLOPT_USERAGENT, "slam-bench (bench data list)");
  long long size = -1;
  long status = 0;
  if (curl_easy_perform(c) == CURLE_OK) {
    curl_easy_getinfo(c, CURLINFO_RESPONSE_CODE, &status);
    curl_off_t n = -1;
    curl_easy_getinfo(c, CURLINFO_CONTENT_LENGTH_DOWNLOAD_T, &n);
    if ((status == 0 || status < 400) && n >= 0) size = static_cast<long long>(n);
  }
  curl_easy_cleanup(c);
  return size;
}

}  // namespace bench
