// The replay driver of the fuzz harnesses: it calls the harness's LLVMFuzzerTestOneInput on every
// file named on the command line (a folder: every regular file in it, sorted by name), then on a
// deterministic stream of seeded random inputs, so builds without libFuzzer (g++, the ASan preset)
// still replay the corpus and fuzz a little.
//
// Usage: vtkshading-fuzz-replay-<name> [--random N] [--seed S] [--max-len L] [files or folders...]
// The random inputs are mutations of the corpus files (bytes flipped, inserted, cut, spliced) and,
// one in four, fresh random bytes. Exit status 0 when every input returned; a crash ends the
// process.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace
{
using Bytes = std::vector<std::uint8_t>;

Bytes ReadFile(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void CollectInputs(const std::string& arg, std::vector<std::filesystem::path>& files)
{
  const std::filesystem::path path(arg);
  if (std::filesystem::is_directory(path))
  {
    std::vector<std::filesystem::path> inFolder;
    for (const auto& entry : std::filesystem::directory_iterator(path))
    {
      if (entry.is_regular_file())
      {
        inFolder.push_back(entry.path());
      }
    }
    std::sort(inFolder.begin(), inFolder.end());
    files.insert(files.end(), inFolder.begin(), inFolder.end());
  }
  else
  {
    files.push_back(path);
  }
}

// One random input: a mutation of a corpus seed, or fresh bytes when there is none (or one in
// four).
Bytes NextRandomInput(std::mt19937_64& rng, const std::vector<Bytes>& seeds, std::size_t maxLen)
{
  Bytes out;
  if (seeds.empty() || rng() % 4 == 0)
  {
    out.resize(rng() % (maxLen + 1));
    for (auto& b : out)
    {
      b = static_cast<std::uint8_t>(rng());
    }
    return out;
  }
  out = seeds[rng() % seeds.size()];
  const int mutations = 1 + static_cast<int>(rng() % 8);
  for (int m = 0; m < mutations; ++m)
  {
    switch (rng() % 5)
    {
      case 0: // flip a byte
        if (!out.empty())
        {
          out[rng() % out.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
        }
        break;
      case 1: // random byte
        if (!out.empty())
        {
          out[rng() % out.size()] = static_cast<std::uint8_t>(rng());
        }
        break;
      case 2: // insert bytes
        if (out.size() < maxLen)
        {
          const std::size_t at = out.empty() ? 0 : rng() % (out.size() + 1);
          out.insert(out.begin() + static_cast<std::ptrdiff_t>(at), 1 + rng() % 8,
            static_cast<std::uint8_t>(rng()));
        }
        break;
      case 3: // cut bytes
        if (!out.empty())
        {
          const std::size_t at = rng() % out.size();
          const std::size_t n = std::min<std::size_t>(out.size() - at, 1 + rng() % 16);
          out.erase(out.begin() + static_cast<std::ptrdiff_t>(at),
            out.begin() + static_cast<std::ptrdiff_t>(at + n));
        }
        break;
      default: // splice with another seed
      {
        const Bytes& other = seeds[rng() % seeds.size()];
        if (!other.empty())
        {
          const std::size_t keep = out.empty() ? 0 : rng() % out.size();
          out.resize(keep);
          const std::size_t from = rng() % other.size();
          out.insert(out.end(), other.begin() + static_cast<std::ptrdiff_t>(from), other.end());
        }
        break;
      }
    }
  }
  if (out.size() > maxLen)
  {
    out.resize(maxLen);
  }
  return out;
}
}

int main(int argc, char** argv)
{
  long long randomCount = 0;
  unsigned long long seed = 1;
  std::size_t maxLen = 4096;
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if ((arg == "--random" || arg == "--seed" || arg == "--max-len") && i + 1 < argc)
    {
      const char* value = argv[++i];
      if (arg == "--random")
      {
        randomCount = std::atoll(value);
      }
      else if (arg == "--seed")
      {
        seed = std::strtoull(value, nullptr, 10);
      }
      else
      {
        maxLen = static_cast<std::size_t>(std::strtoull(value, nullptr, 10));
      }
    }
    else
    {
      CollectInputs(arg, files);
    }
  }
  std::vector<Bytes> seeds;
  for (const auto& file : files)
  {
    seeds.push_back(ReadFile(file));
    LLVMFuzzerTestOneInput(seeds.back().data(), seeds.back().size());
  }
  std::mt19937_64 rng(seed);
  for (long long i = 0; i < randomCount; ++i)
  {
    const Bytes input = NextRandomInput(rng, seeds, maxLen);
    LLVMFuzzerTestOneInput(input.data(), input.size());
  }
  std::printf("replayed %zu corpus inputs and %lld random inputs (seed %llu)\n", files.size(),
    randomCount, seed);
  return 0;
}
