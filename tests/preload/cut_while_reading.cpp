/// A test-only LD_PRELOAD library: it truncates, or removes, an input while swath is reading
/// it, so that tests/engine/cli/cut_while_reading.sh can check what a user sees when a file
/// changes under a running job (another job rewriting it, a network file system losing it)
/// deterministically, without racing a second process against the reads.
///
/// SWATH_TEST_CUT_WHILE_READING="NAME:truncate" or "NAME:vanish": the first read of a file
/// whose name is NAME that does not start at its beginning (the header has been read: the
/// reader is in the file's body) and reaches past half of its size first cuts the file, then
/// reads. `truncate` cuts the
/// file to half its size; `vanish` empties and unlinks it (on a local disk an unlinked file
/// stays readable through the handles already open; emptied, it reads as a lost file does).
/// Files are followed from fopen(3) (GDAL's and libstdc++'s way in) to their reads by
/// fread(3), read(2) and pread(2).

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <string>

namespace {

template <typename Function>
Function realFunction(const char* name) {
  return reinterpret_cast<Function>(dlsym(RTLD_NEXT, name));
}

struct Cut {
  std::string name;
  bool vanish = false;
};

bool parseCut(Cut& cut) {
  const char* text = std::getenv("SWATH_TEST_CUT_WHILE_READING");
  if (text == nullptr) return false;
  const std::string spec(text);
  const auto colon = spec.rfind(':');
  if (colon == std::string::npos || colon == 0) return false;
  cut.name = spec.substr(0, colon);
  const std::string how = spec.substr(colon + 1);
  cut.vanish = how == "vanish";
  return how == "vanish" || how == "truncate";
}

const Cut* armedCut() {
  static Cut cut;
  static const bool armed = parseCut(cut);
  return armed ? &cut : nullptr;
}

bool nameIs(const char* path, const std::string& name) {
  const char* slash = std::strrchr(path, '/');
  return name == (slash == nullptr ? path : slash + 1);
}

/// The descriptors of the files followed, with their paths; whether the cut happened.
struct Followed {
  std::mutex mutex;
  std::map<int, std::string> pathByDescriptor;
  bool done = false;
};

Followed& followed() {
  static auto* f = new Followed;  // leaked: reads may come while static destructors run
  return *f;
}

void follow(std::FILE* file, const char* path) {
  const Cut* cut = armedCut();
  if (file == nullptr || path == nullptr || cut == nullptr || !nameIs(path, cut->name)) return;
  Followed& f = followed();
  std::lock_guard lock(f.mutex);
  f.pathByDescriptor[fileno(file)] = path;
}

/// Before a read of `bytes` from `descriptor` at `offset`: cuts the file if this read is the one.
void beforeRead(int descriptor, off_t offset, std::size_t bytes) {
  const Cut* cut = armedCut();
  if (cut == nullptr || descriptor < 0) return;
  Followed& f = followed();
  std::lock_guard lock(f.mutex);
  if (f.done) return;
  const auto it = f.pathByDescriptor.find(descriptor);
  if (it == f.pathByDescriptor.end()) return;
  struct stat status {};
  if (fstat(descriptor, &status) != 0 || status.st_size < 2 || offset <= 0 ||
      offset + static_cast<off_t>(bytes) <= status.st_size / 2) {
    return;
  }
  f.done = true;
  const std::string& path = it->second;
  if (cut->vanish) {
    truncate(path.c_str(), 0);
    unlink(path.c_str());
  } else {
    truncate(path.c_str(), status.st_size / 2);
  }
  std::fprintf(stderr, "cut_while_reading: %s %s at byte %lld of %lld\n",
               cut->vanish ? "removed" : "truncated", path.c_str(),
               static_cast<long long>(offset), static_cast<long long>(status.st_size));
}

}  // namespace

extern "C" {

std::FILE* fopen(const char* path, const char* mode) {
  static const auto real = realFunction<std::FILE* (*)(const char*, const char*)>("fopen");
  std::FILE* file = real(path, mode);
  follow(file, path);
  return file;
}

std::FILE* fopen64(const char* path, const char* mode) {
  static const auto real = realFunction<std::FILE* (*)(const char*, const char*)>("fopen64");
  std::FILE* file = real(path, mode);
  follow(file, path);
  return file;
}

int fclose(std::FILE* file) {
  static const auto real = realFunction<int (*)(std::FILE*)>("fclose");
  if (file != nullptr && armedCut() != nullptr) {
    Followed& f = followed();
    std::lock_guard lock(f.mutex);
    f.pathByDescriptor.erase(fileno(file));
  }
  return real(file);
}

std::size_t fread(void* buffer, std::size_t size, std::size_t count, std::FILE* file) {
  static const auto real =
      realFunction<std::size_t (*)(void*, std::size_t, std::size_t, std::FILE*)>("fread");
  if (file != nullptr && armedCut() != nullptr) beforeRead(fileno(file), ftello(file), size * count);
  return real(buffer, size, count, file);
}

ssize_t read(int descriptor, void* buffer, std::size_t count) {
  static const auto real = realFunction<ssize_t (*)(int, void*, std::size_t)>("read");
  if (armedCut() != nullptr) beforeRead(descriptor, lseek(descriptor, 0, SEEK_CUR), count);
  return real(descriptor, buffer, count);
}

ssize_t pread64(int descriptor, void* buffer, std::size_t count, off_t offset) {
  static const auto real = realFunction<ssize_t (*)(int, void*, std::size_t, off_t)>("pread64");
  if (armedCut() != nullptr) beforeRead(descriptor, offset, count);
  return real(descriptor, buffer, count, offset);
}

}  // extern "C"
