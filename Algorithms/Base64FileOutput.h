// Writing a large base64-encoded file fast: where the bytes go (a Linux descriptor with direct I/O, or a C stream
// anywhere), the encoder that fills 4 MiB buffers while a writer thread empties them, and the file that a failed
// write leaves whole. The output layer of the fast .vtp writer (Filters/lpsVTPWriter.cxx, the only includer: the
// definitions are inline here).
#pragma once

#include "Base64.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <future>
#include <memory>
#include <new>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#if defined(__linux__)
#define LPS_LINUX_FILES 1 // direct I/O, the replace-by-rename rule's ownership and xattr checks
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/xattr.h>
#include <unistd.h>
#else
#define LPS_LINUX_FILES 0
#endif

namespace lps
{
namespace base64file
{

/// Where the file's bytes go: a Linux descriptor, which can bypass the page cache, or a C stream (any platform).
class ByteSink
{
public:
  virtual ~ByteSink() = default;
  /// As POSIX write: the bytes written (> 0), or −1 with errno set.
  virtual long long writeSome(const char* data, std::size_t count) = 0;
  /// Turns direct I/O on or off; false when refused (a C stream has none).
  virtual bool setDirect(bool on) { return !on; }
  /// Whether direct I/O may help: a regular file, on Linux.
  virtual bool regularFile() const { return false; }
  /// Closes; false with errno set when that failed (a C stream's buffered bytes reach the file here).
  virtual bool close() = 0;
};

/// A C stream: the portable path.
class StreamSink final : public ByteSink
{
public:
  explicit StreamSink(std::FILE* file)
    : File(file)
  {
  }
  ~StreamSink() override
  {
    if (this->File)
    {
      std::fclose(this->File);
    }
  }
  long long writeSome(const char* data, std::size_t count) override
  {
    const std::size_t written = std::fwrite(data, 1, count, this->File);
    if (written == 0)
    {
      errno = errno ? errno : EIO;
      return -1;
    }
    return static_cast<long long>(written);
  }
  bool close() override
  {
    std::FILE* file = std::exchange(this->File, nullptr);
    return std::fclose(file) == 0;
  }

private:
  std::FILE* File;
};

#if LPS_LINUX_FILES
/// A Linux descriptor, with O_DIRECT on request.
class DescriptorSink final : public ByteSink
{
public:
  explicit DescriptorSink(int fd)
    : File(fd)
  {
  }
  ~DescriptorSink() override
  {
    if (this->File >= 0)
    {
      ::close(this->File);
    }
  }
  long long writeSome(const char* data, std::size_t count) override { return ::write(this->File, data, count); }
  bool setDirect(bool on) override
  {
    const int flags = ::fcntl(this->File, F_GETFL);
    return flags >= 0 && ::fcntl(this->File, F_SETFL, on ? (flags | O_DIRECT) : (flags & ~O_DIRECT)) == 0;
  }
  bool regularFile() const override
  {
    struct stat info;
    return ::fstat(this->File, &info) == 0 && S_ISREG(info.st_mode);
  }
  bool close() override { return ::close(std::exchange(this->File, -1)) == 0; }

private:
  int File;
};
#endif

struct Block
{
  const unsigned char* data = nullptr;
  std::uint64_t bytes = 0;      ///< in the file: after narrowing, 4 per double
  bool doublesToFloats = false; ///< data holds bytes / 4 doubles, written as floats
  std::uint64_t encodedLength() const { return 4 * ((8 + this->bytes + 2) / 3); }
};

/// How the file's bytes reach the disk. A large file (64 MiB or more) is written with O_DIRECT, bypassing the page
/// cache, while the disk takes it at 1 GiB/s or more (the faster of its first two buffers decides; a slower disk gets
/// the rest through the cache, which then returns at memory speed). Where filling the page cache is slow, as on this
/// project's virtual machines, that was the larger part of the write: 245 MB cold took 0.38–0.41 s through the cache,
/// 0.08–0.10 s direct (dd). LPS_DIRECT_WRITE=0 or 1 forces either way.
enum class DirectWrites
{
  Never,
  Try,   ///< the first two whole buffers direct, then direct while that was fast
  Always ///< every whole buffer (the last, partial one goes through the cache)
};

inline DirectWrites directWrites(const ByteSink& sink, std::uint64_t totalBytes)
{
  if (!sink.regularFile())
  {
    return DirectWrites::Never;
  }
  if (const char* forced = std::getenv("LPS_DIRECT_WRITE"))
  {
    if (std::strcmp(forced, "0") == 0)
    {
      return DirectWrites::Never;
    }
    if (std::strcmp(forced, "1") == 0)
    {
      return DirectWrites::Always;
    }
  }
  return totalBytes >= (std::uint64_t(64) << 20) ? DirectWrites::Try : DirectWrites::Never;
}

/// Bytes (the XML, base64-encoded blocks) into 4 MiB buffers; a full buffer goes to a writer thread while the next
/// one fills, so that encoding and writing overlap. Every buffer but the last is whole and 4 KiB-aligned in memory
/// and in the file, as direct I/O needs.
class Base64File
{
public:
  Base64File(ByteSink& sink, DirectWrites direct)
    : Sink(sink)
    , Direct(direct)
  {
  }

  ~Base64File() { this->finish(); }

  /// Appends bytes as they are.
  void raw(const char* data, std::size_t count)
  {
    while (count > 0)
    {
      const std::size_t take = std::min(count, BufferBytes - this->Used);
      std::memcpy(this->Buffer.get() + this->Used, data, take);
      this->Used += take;
      data += take;
      count -= take;
      if (this->Used == BufferBytes)
      {
        this->handOver();
      }
    }
  }

  /// Appends one array's data: its UInt64 byte count and its bytes, encoded as one base64 stream.
  void write(const Block& block)
  {
    if (block.doublesToFloats)
    {
      this->writeAsFloats(reinterpret_cast<const double*>(block.data), block.bytes / sizeof(float));
      return;
    }
    // The 8-byte header plus the first data byte make 9 bytes (a multiple of 3), so the rest of the data can be
    // encoded straight from the array.
    unsigned char head[9];
    std::memcpy(head, &block.bytes, 8);
    const std::uint64_t lead = block.bytes > 0 ? 1 : 0;
    if (lead)
    {
      head[8] = block.data[0];
    }
    this->encode(head, 8 + lead, block.bytes == 0);
    if (block.bytes > lead)
    {
      this->encode(block.data + lead, block.bytes - lead, true);
    }
  }

  /// Appends doubles as a block of floats: its UInt64 byte count and the values rounded to single precision, one
  /// base64 stream converted a chunk at a time (every chunk but the last a multiple of 3 bytes long).
  void writeAsFloats(const double* values, std::uint64_t count)
  {
    constexpr std::uint64_t Chunk = 3 * 4096; // floats
    float floats[Chunk];
    unsigned char head[12];
    const std::uint64_t bytes = count * sizeof(float);
    std::memcpy(head, &bytes, 8);
    const std::uint64_t lead = count > 0 ? 1 : 0; // 8 header bytes and one float make 12, a multiple of 3
    if (lead)
    {
      const float first = static_cast<float>(values[0]);
      std::memcpy(head + 8, &first, sizeof(float));
    }
    this->encode(head, 8 + 4 * lead, count <= lead);
    for (std::uint64_t i = lead; i < count; i += Chunk)
    {
      const std::uint64_t take = std::min(Chunk, count - i);
      std::transform(values + i, values + i + take, floats, [](double v) { return static_cast<float>(v); });
      this->encode(reinterpret_cast<const unsigned char*>(floats), take * sizeof(float), i + take == count);
    }
  }

  /// Writes what is left and waits for the writer; false when a write failed (error() then says why).
  bool finish()
  {
    if (this->Used > 0)
    {
      this->handOver();
    }
    this->wait();
    return this->Ok;
  }

  /// The failed write's errno text ("" when none failed).
  const std::string& error() const { return this->Error; }

private:
  static constexpr std::size_t BufferBytes = std::size_t(4) << 20;
  static constexpr std::size_t Alignment = 4096; // of memory, file offsets and lengths for O_DIRECT

  using Storage = std::unique_ptr<char, decltype(&std::free)>;
  static Storage allocate()
  {
    Storage storage(static_cast<char*>(std::aligned_alloc(Alignment, BufferBytes)), &std::free); // C++17
    if (!storage)
    {
      throw std::bad_alloc();
    }
    return storage;
  }

  /// Encodes bytes; only the last call of a block may end with a partial triple (padded with '=').
  void encode(const unsigned char* in, std::uint64_t count, bool last)
  {
    std::uint64_t i = 0;
    while (i + 3 <= count)
    {
      if (BufferBytes - this->Used < 4) // a group across two buffers
      {
        char group[4];
        encodeBase64Triples(in + i, 1, group, 3);
        this->raw(group, 4);
        i += 3;
        continue;
      }
      // As many whole triples as fit in the buffer at once.
      const std::uint64_t triples = std::min<std::uint64_t>((BufferBytes - this->Used) / 4, (count - i) / 3);
      encodeBase64Triples(in + i, triples, this->Buffer.get() + this->Used, count - i);
      i += 3 * triples;
      this->Used += 4 * triples;
      if (this->Used == BufferBytes)
      {
        this->handOver();
      }
    }
    if (i < count && last)
    {
      const std::uint32_t b0 = in[i], b1 = i + 1 < count ? in[i + 1] : 0;
      const char group[4] = { Base64Alphabet[b0 >> 2], Base64Alphabet[((b0 & 3) << 4) | (b1 >> 4)],
        i + 1 < count ? Base64Alphabet[(b1 & 15) << 2] : '=', '=' };
      this->raw(group, 4);
    }
  }

  void wait()
  {
    if (this->Pending.valid())
    {
      this->Ok = this->Pending.get() && this->Ok;
    }
  }

  /// Gives the filled buffer to the writer thread (after the previous one is written) and goes on in the other.
  void handOver()
  {
    const std::size_t used = this->Used;
    this->Used = 0; // after a failed write too: encoding goes on (into the void) and the caller sees the failure
    this->wait();
    if (!this->Ok)
    {
      return;
    }
    std::swap(this->Buffer, this->Writing);
    try
    {
      this->Pending = std::async(std::launch::async, [this, used] { return this->writeOut(used); });
    }
    catch (const std::system_error&) // no thread to be had: write here
    {
      this->Ok = this->writeOut(used);
    }
  }

  /// Sets or clears O_DIRECT; false when the file system refuses it.
  bool setDirect(bool on)
  {
    if (on == this->DirectOn)
    {
      return true;
    }
    if (!this->Sink.setDirect(on))
    {
      return false;
    }
    this->DirectOn = on;
    return true;
  }

  /// Writes the handed-over buffer (on the writer thread, one buffer at a time); keeps errno's text.
  bool writeOut(std::size_t used)
  {
    const bool whole = used == BufferBytes;
    bool direct = whole && this->Direct != DirectWrites::Never;
    if (!this->setDirect(direct))
    {
      direct = false;
      this->Direct = DirectWrites::Never; // refused: the cache from here on
    }
    const auto start = std::chrono::steady_clock::now();
    const char* data = this->Writing.get();
    std::size_t left = used;
    while (left > 0)
    {
      const long long written = this->Sink.writeSome(data, left);
      if (written < 0 && errno == EINTR)
      {
        continue;
      }
      if (written < 0 && errno == EINVAL && this->DirectOn)
      {
        this->Direct = DirectWrites::Never; // this file system takes no direct writes after all
        if (this->setDirect(false))
        {
          continue;
        }
        errno = EINVAL;
      }
      if (written <= 0)
      {
        this->Error = written < 0 ? std::strerror(errno) : "nothing written";
        return false;
      }
      data += written;
      left -= static_cast<std::size_t>(written);
      if (left > 0 && this->DirectOn) // a short direct write leaves the offset unaligned: the cache for the rest
      {
        this->Direct = DirectWrites::Never;
        this->setDirect(false);
      }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (direct && this->Direct == DirectWrites::Try)
    {
      constexpr double FastDisk = double(std::size_t(1) << 30); // bytes per second
      this->FastestTrial = std::min(this->FastestTrial, seconds);
      if (++this->Trials == 2 && this->FastestTrial * FastDisk > static_cast<double>(BufferBytes))
      {
        this->Direct = DirectWrites::Never; // a slow disk: the page cache takes the rest faster
      }
      else if (this->Trials == 2)
      {
        this->Direct = DirectWrites::Always;
      }
    }
    return true;
  }

  ByteSink& Sink;
  DirectWrites Direct;
  bool DirectOn = false;
  int Trials = 0;
  double FastestTrial = 1e300;
  std::string Error;
  Storage Buffer = allocate();
  Storage Writing = allocate();
  std::size_t Used = 0;
  std::future<bool> Pending;
  bool Ok = true;
};

/// Where the bytes go. A regular file that is ours alone (one link, our user and group, writable, no set-id bits, no
/// extended attributes such as ACLs or security labels, which a new file would not inherit) is replaced by a
/// temporary file written beside it, which takes the name once complete: a write that fails leaves the old file
/// whole. The old file is removed just before the rename, not renamed over: ext4 starts writing the new data back,
/// in the caller's time, when a file replaces another by rename or by truncation and rewriting (and so, after a
/// power loss, the new name may hold nothing, as after truncating in place without that flush). Anything else (a new
/// name, a symlink, a device such as /dev/null, a file we may not write, a directory we may not write in) is opened
/// and written in place; lps batch writes its own temporary names and renames them itself.
class OutputFile
{
public:
  /// portable: a C stream on the path, written in place (the path every platform has).
  OutputFile(std::string path, bool portable)
    : Path(std::move(path))
    , Portable(portable || !LPS_LINUX_FILES)
  {
  }
  ~OutputFile()
  {
    if (!this->Temporary.empty())
    {
      std::remove(this->Temporary.c_str()); // not committed: the write failed, the old file is untouched
    }
  }
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// The sink to write to, or nullptr (errno says why).
  std::unique_ptr<ByteSink> open()
  {
    if (this->Portable)
    {
      std::FILE* file = std::fopen(this->Path.c_str(), "wb");
      return file ? std::unique_ptr<ByteSink>(new StreamSink(file)) : nullptr;
    }
#if LPS_LINUX_FILES
    if (this->replaceable())
    {
      std::string name = this->Path + ".lps-XXXXXX";
      const int fd = ::mkostemp(name.data(), O_CLOEXEC);
      if (fd >= 0)
      {
        if (::fchmod(fd, this->Mode) == 0)
        {
          this->Temporary = name;
          return std::unique_ptr<ByteSink>(new DescriptorSink(fd));
        }
        ::close(fd);
        std::remove(name.c_str());
      }
    }
    const int fd = ::open(this->Path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    return fd >= 0 ? std::unique_ptr<ByteSink>(new DescriptorSink(fd)) : nullptr;
#else
    return nullptr;
#endif
  }

  /// Puts a temporary file in place (after the sink was closed); false with error set when that failed.
  bool commit(std::string& error)
  {
    if (this->Temporary.empty())
    {
      return true;
    }
    if (std::remove(this->Path.c_str()) != 0 && errno != ENOENT)
    {
      error = std::string("cannot replace the old file: ") + std::strerror(errno);
      return false; // the old file is still there; the destructor removes the temporary
    }
    if (std::rename(this->Temporary.c_str(), this->Path.c_str()) != 0)
    {
      // The old file is gone: keep the new one where it is, and say where.
      error = std::string("cannot rename '") + this->Temporary + "' to it: " + std::strerror(errno) +
        "; the new file is kept under that name";
      this->Temporary.clear();
      return false;
    }
    this->Temporary.clear();
    return true;
  }

private:
#if LPS_LINUX_FILES
  bool replaceable()
  {
    struct stat existing;
    if (::lstat(this->Path.c_str(), &existing) != 0 || !S_ISREG(existing.st_mode) || existing.st_nlink != 1 ||
      existing.st_uid != ::geteuid() || existing.st_gid != ::getegid() ||
      (existing.st_mode & (S_ISUID | S_ISGID)) != 0 || ::access(this->Path.c_str(), W_OK) != 0)
    {
      return false;
    }
    const ssize_t attributes = ::listxattr(this->Path.c_str(), nullptr, 0);
    if (attributes != 0) // some (ACLs, labels), or no way to know
    {
      return false;
    }
    this->Mode = existing.st_mode & 0777;
    return true;
  }
  mode_t Mode = 0;
#endif

  std::string Path;
  bool Portable;
  std::string Temporary;
};

/// One inline DataArray: the XML before its data (the element's start tag, and whatever precedes it), then its block.
} // namespace base64file
} // namespace lps
