#pragma once
// HTTP(S) and file:// downloads through libcurl: into DEST.part, resumed with a Range request
// after an interruption, retried with back-off, then renamed to DEST. A progress bar on a
// terminal, plain lines otherwise.
#include <functional>
#include <string>

#include "src/util/error.h"

namespace bench {

struct DownloadOptions {
  int retries = 5;             // attempts after the first, on network errors and HTTP 5xx/429
  double backoff_seconds = 1;  // the wait before retry k is backoff * 2^(k-1), at most 60 s
  long stall_seconds = 60;     // a transfer slower than min_rate for this long is retried
  long min_rate = 1000;        // bytes per second (BENCH_DATA_MIN_RATE): a server that trickles is cut
  long max_seconds = 43200;    // one file's download, all attempts together (BENCH_DATA_TIMEOUT): 12 h
  bool terminal = false;       // a progress bar (\r) instead of plain lines
  bool quiet = false;
  std::string label;  // what the progress lines name
};

// Thrown for an answer that retrying cannot change (HTTP 404, a file:// path that is missing).
struct NotFound : Error {
  using Error::Error;
};

// Downloads url to dest (atomically: dest appears only when complete). Returns the size.
// Errors (bench::Error) name the URL and the HTTP status or the network or disk problem; a disk
// that fills up removes the partial file; an HTML page answered for a file that is not one (an
// error or login page served with 200) is an error, and nothing of it is kept.
long long download(const std::string& url, const std::string& dest, const DownloadOptions& o);

// "12.3 MB".
std::string humanBytes(double bytes);

// The size the server announces (a HEAD request), or -1 when it does not say.
long long remoteSize(const std::string& url, long timeout_seconds = 20);

}  // namespace bench
