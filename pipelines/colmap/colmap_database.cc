#include "pipelines/colmap/colmap_database.h"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <tuple>

#include "src/util/error.h"

namespace bench {
namespace {

// COLMAP's pair id of images a < b (database.h: kMaxNumImages = 2^31 - 1).
constexpr long long kMaxNumImages = 2147483647LL;

struct Db {
  sqlite3* db = nullptr;
  std::string path;
  ~Db() { sqlite3_close(db); }
  [[noreturn]] void fail(const std::string& what) const { throw fileError(path, 0, what); }
  // An error SQLite reported, with its message.
  [[noreturn]] void failSqlite(const std::string& what) const { fail(what + (db ? std::string(": ") + sqlite3_errmsg(db) : "")); }
};

struct Statement {
  sqlite3_stmt* s = nullptr;
  Statement(const Db& db, const char* sql) {
    if (sqlite3_prepare_v2(db.db, sql, -1, &s, nullptr) != SQLITE_OK) db.failSqlite(std::string("not a COLMAP database (") + sql + ")");
  }
  ~Statement() { sqlite3_finalize(s); }
  bool step(const Db& db) const {
    const int rc = sqlite3_step(s);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) db.failSqlite("cannot read");
    return false;
  }
};

// A blob of rows x cols values of T, or an error naming the table and the row.
template <class T>
std::vector<T> blob(const Db& db, const Statement& st, int col, long long rows, long long cols, const std::string& where) {
  const void* data = sqlite3_column_blob(st.s, col);
  const long long bytes = sqlite3_column_bytes(st.s, col);
  if (rows < 0 || cols < 0 || bytes != rows * cols * static_cast<long long>(sizeof(T)))
    db.fail(where + ": a blob of " + std::to_string(bytes) + " bytes for " + std::to_string(rows) + " x " + std::to_string(cols) + " values of " +
            std::to_string(sizeof(T)) + " bytes");
  std::vector<T> v(static_cast<std::size_t>(rows * cols));
  if (bytes > 0) std::memcpy(v.data(), data, static_cast<std::size_t>(bytes));
  return v;
}

// Runs one statement with its bindings (1-based), or fails naming what it was writing.
struct Insert {
  const Db& db;
  Statement st;
  Insert(const Db& d, const char* sql) : db(d), st(d, sql) {}
  Insert& integer(int i, long long v) {
    sqlite3_bind_int64(st.s, i, v);
    return *this;
  }
  Insert& text(int i, const std::string& v) {
    sqlite3_bind_text(st.s, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  template <class T>
  Insert& data(int i, const std::vector<T>& v) {
    sqlite3_bind_blob(st.s, i, v.data(), static_cast<int>(v.size() * sizeof(T)), SQLITE_TRANSIENT);
    return *this;
  }
  void run(const std::string& what) {
    if (sqlite3_step(st.s) != SQLITE_DONE) db.failSqlite("cannot write " + what);
    sqlite3_reset(st.s);
    sqlite3_clear_bindings(st.s);
  }
};

}  // namespace

void writeColmapDatabase(const std::string& path, const ColmapDatabaseInput& in) {
  Db db;
  db.path = path;
  if (sqlite3_open_v2(path.c_str(), &db.db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) db.failSqlite("cannot open");
  if (sqlite3_exec(db.db, "BEGIN", nullptr, nullptr, nullptr) != SQLITE_OK) db.failSqlite("cannot write");
  const std::vector<double> params = {in.K.fx, in.K.fy, in.K.cx + 0.5, in.K.cy + 0.5};
  constexpr int kPinhole = 1;  // COLMAP's camera model id of PINHOLE
  Insert(db, "INSERT INTO cameras (camera_id, model, width, height, params, prior_focal_length) VALUES (1, ?, ?, ?, ?, 1)")
      .integer(1, kPinhole)
      .integer(2, in.K.width)
      .integer(3, in.K.height)
      .data(4, params)
      .run("the camera");
  Insert image(db, "INSERT INTO images (image_id, name, camera_id) VALUES (?, ?, 1)");
  Insert keypoints(db, "INSERT INTO keypoints (image_id, rows, cols, data) VALUES (?, ?, 4, ?)");
  for (std::size_t i = 0; i < in.names.size(); ++i) {
    const long long id = static_cast<long long>(i) + 1;
    image.integer(1, id).text(2, in.names[i]).run("image " + in.names[i]);
    std::vector<float> k;  // x y scale orientation, COLMAP's pixel convention
    for (std::size_t j = 0; j < in.keypoints[i].size(); ++j)
      k.insert(k.end(), {static_cast<float>(in.keypoints[i][j].x() + 0.5), static_cast<float>(in.keypoints[i][j].y() + 0.5), in.scales[i][j], 0.0f});
    keypoints.integer(1, id).integer(2, static_cast<long long>(in.keypoints[i].size())).data(3, k).run("the keypoints of " + in.names[i]);
  }
  Insert matches(db, "INSERT INTO matches (pair_id, rows, cols, data) VALUES (?, ?, 2, ?)");
  Insert geometry(db,
                  "INSERT INTO two_view_geometries (pair_id, rows, cols, data, config, F, E, H, qvec, tvec) VALUES (?, ?, 2, ?, 2, ?, ?, ?, ?, ?)");
  const std::vector<double> zero(9, 0.0), qvec = {1, 0, 0, 0}, tvec = {0, 0, 0};
  for (const VerifiedPair& p : in.pairs) {
    if (p.a >= p.b) throw fileError(path, 0, "a pair of images " + std::to_string(p.a) + " and " + std::to_string(p.b) + " out of order");
    const long long pair_id = kMaxNumImages * (p.a + 1) + (p.b + 1);
    std::vector<std::uint32_t> m;
    for (const auto& [x, y] : p.matches) m.insert(m.end(), {static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y)});
    const long long rows = static_cast<long long>(p.matches.size());
    const std::string what = "the matches of images " + std::to_string(p.a) + " and " + std::to_string(p.b);
    matches.integer(1, pair_id).integer(2, rows).data(3, m).run(what);
    // The mapper estimates each pair's geometry again from its inliers; F, E, H are not read.
    geometry.integer(1, pair_id).integer(2, rows).data(3, m).data(4, zero).data(5, zero).data(6, zero).data(7, qvec).data(8, tvec).run(what);
  }
  if (sqlite3_exec(db.db, "COMMIT", nullptr, nullptr, nullptr) != SQLITE_OK) db.failSqlite("cannot write");
}

ColmapDatabase readColmapDatabase(const std::string& path, bool descriptors) {
  Db db;
  db.path = path;
  if (sqlite3_open_v2(path.c_str(), &db.db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) db.failSqlite("cannot open");
  ColmapDatabase out;
  std::map<long, std::size_t> slot;
  {
    Statement st(db, "SELECT image_id, name FROM images ORDER BY image_id");
    while (st.step(db)) {
      ColmapDatabaseImage im;
      im.id = sqlite3_column_int64(st.s, 0);
      const unsigned char* name = sqlite3_column_text(st.s, 1);
      im.name = name ? reinterpret_cast<const char*>(name) : "";
      slot[im.id] = out.images.size();
      out.images.push_back(std::move(im));
    }
  }
  // Each row of a per-image table (keypoints, descriptors): its image, rows, columns and blob.
  auto perImage = [&](const char* table, auto&& read) {
    Statement st(db, (std::string("SELECT image_id, rows, cols, data FROM ") + table).c_str());
    while (st.step(db)) {
      const long id = sqlite3_column_int64(st.s, 0);
      const long long rows = sqlite3_column_int64(st.s, 1), cols = sqlite3_column_int64(st.s, 2);
      const std::string where = std::string(table) + " of image_id " + std::to_string(id);
      const auto it = slot.find(id);
      if (it == slot.end()) db.fail(where + ": no such image");
      read(st, out.images[it->second], rows, cols, where);
    }
  };
  perImage("keypoints", [&](const Statement& st, ColmapDatabaseImage& im, long long rows, long long cols, const std::string& where) {
    if (rows > 0 && cols != 2 && cols != 4 && cols != 6) db.fail(where + ": " + std::to_string(cols) + " columns (2, 4 or 6 expected)");
    const std::vector<float> v = blob<float>(db, st, 3, rows, cols, where);
    for (long long r = 0; r < rows; ++r) {
      const float* k = &v[static_cast<std::size_t>(r * cols)];
      if (!std::isfinite(k[0]) || !std::isfinite(k[1])) db.fail(where + ", row " + std::to_string(r) + ": a coordinate that is not a number");
      im.keypoints.emplace_back(k[0] - 0.5, k[1] - 0.5);
      float scale = 1, orientation = 0;
      if (cols == 4) {
        scale = k[2];
        orientation = k[3];
      }
      if (cols == 6) {
        scale = 0.5f * (std::hypot(k[2], k[4]) + std::hypot(k[3], k[5]));  // as FeatureKeypoint::ComputeScale
        orientation = std::atan2(k[4], k[2]);                              // and ComputeOrientation
      }
      im.scales.push_back(scale);
      im.orientations.push_back(orientation);
    }
  });
  if (descriptors) {
    perImage("descriptors", [&](const Statement& st, ColmapDatabaseImage& im, long long rows, long long cols, const std::string& where) {
      if (cols != 128 || rows != static_cast<long long>(im.keypoints.size()))
        db.fail(where + ": " + std::to_string(rows) + " x " + std::to_string(cols) + " (" + std::to_string(im.keypoints.size()) + " x 128 expected)");
      im.descriptors = blob<std::uint8_t>(db, st, 3, rows, cols, where);
    });
    for (const ColmapDatabaseImage& im : out.images)
      if (im.descriptors.size() != 128 * im.keypoints.size()) db.fail("image_id " + std::to_string(im.id) + " has no descriptors");
  }
  {
    // Every geometry with inliers, watermarks too: COLMAP's mapper takes them all by default.
    Statement st(db, "SELECT pair_id, rows, cols, data, config FROM two_view_geometries WHERE rows > 0");
    while (st.step(db)) {
      const long long pair_id = sqlite3_column_int64(st.s, 0);
      const long long rows = sqlite3_column_int64(st.s, 1), cols = sqlite3_column_int64(st.s, 2);
      ColmapDatabasePair p;
      p.image_b = static_cast<long>(pair_id % kMaxNumImages);
      p.image_a = static_cast<long>((pair_id - p.image_b) / kMaxNumImages);
      p.config = sqlite3_column_int(st.s, 4);
      const std::string where = "two_view_geometries of images " + std::to_string(p.image_a) + " and " + std::to_string(p.image_b);
      const auto a = slot.find(p.image_a), b = slot.find(p.image_b);
      if (a == slot.end() || b == slot.end() || p.image_a >= p.image_b) db.fail(where + ": no such pair of images");
      if (cols != 2) db.fail(where + ": " + std::to_string(cols) + " columns (2 expected)");
      const std::vector<std::uint32_t> v = blob<std::uint32_t>(db, st, 3, rows, cols, where);
      const std::size_t na = out.images[a->second].keypoints.size(), nb = out.images[b->second].keypoints.size();
      for (long long r = 0; r < rows; ++r) {
        const std::uint32_t i = v[static_cast<std::size_t>(2 * r)], j = v[static_cast<std::size_t>(2 * r + 1)];
        if (i >= na || j >= nb) db.fail(where + ", row " + std::to_string(r) + ": a keypoint index out of range");
        p.inliers.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
      out.pairs.push_back(std::move(p));
    }
  }
  {
    Statement st(db, "SELECT count(*) FROM matches WHERE rows > 0");
    if (st.step(db)) out.matched_pairs = static_cast<std::size_t>(sqlite3_column_int64(st.s, 0));
  }
  std::sort(out.pairs.begin(), out.pairs.end(),
            [](const ColmapDatabasePair& x, const ColmapDatabasePair& y) { return std::tie(x.image_a, x.image_b) < std::tie(y.image_a, y.image_b); });
  return out;
}

}  // namespace bench
