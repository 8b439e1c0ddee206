#include "ui/charts/sample_history.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace hexamill::ui {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

MinMax emptyMinMax()
{
    return MinMax{kInf, -kInf};
}

void merge(MinMax &into, const MinMax &other)
{
    into.min = std::min(into.min, other.min);
    into.max = std::max(into.max, other.max);
}

template<class T>
void appendNumber(std::string &out, T value)
{
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, r.ptr);
}

} // namespace

void SampleHistory::MinMaxArray::push_back(const MinMax &value)
{
    const std::size_t offset = m_size & ((std::size_t(1) << kShift) - 1);
    if (offset == 0)
        m_blocks.push_back(std::make_unique_for_overwrite<MinMax[]>(std::size_t(1) << kShift));
    m_blocks.back()[offset] = value;
    ++m_size;
}

void SampleHistory::MinMaxArray::clear()
{
    m_blocks.clear();
    m_blocks.shrink_to_fit();
    m_size = 0;
}

std::size_t SampleHistory::MinMaxArray::capacityBytes() const
{
    return m_blocks.size() * (sizeof(MinMax) << kShift)
           + m_blocks.capacity() * sizeof(std::unique_ptr<MinMax[]>);
}

SampleHistory::SampleHistory() = default;
SampleHistory::~SampleHistory() = default;

int SampleHistory::channel(ChartQuantity quantity, int actuator)
{
    if (quantity == ChartQuantity::TipError)
        return kChannels - 1;
    return static_cast<int>(quantity) * kActuators + actuator;
}

std::size_t SampleHistory::levelBlock(int level)
{
    std::size_t size = kLevel0Block;
    for (int k = 0; k < level; ++k)
        size *= kLevelFactor;
    return size;
}

void SampleHistory::clear()
{
    m_chunks.clear();
    m_chunks.shrink_to_fit();
    m_runs.clear();
    m_runs.shrink_to_fit();
    for (Level &level : m_levels)
        for (MinMaxArray &blocks : level.block)
            blocks.clear();
    m_size = 0;
}

void SampleHistory::append(const control::ControlSample *samples, std::size_t count)
{
    for (std::size_t k = 0; k < count; ++k) {
        const control::ControlSample &s = samples[k];
        const std::size_t offset = m_size & (kChunkSize - 1);
        if (offset == 0)
            m_chunks.push_back(std::make_unique_for_overwrite<Chunk>());
        Chunk &chunk = *m_chunks.back();
        chunk.time[offset] = s.time;
        for (int a = 0; a < kActuators; ++a) {
            chunk.column[a][offset] = static_cast<float>(s.lengthActual[a]);
            // The error in double first: rounding both lengths to float would leave it only a
            // 0.06 µm resolution.
            chunk.column[kActuators + a][offset]
                = static_cast<float>(s.lengthDesired[a] - s.lengthActual[a]);
            chunk.column[2 * kActuators + a][offset] = static_cast<float>(s.rateDesired[a]);
            chunk.column[3 * kActuators + a][offset] = static_cast<float>(s.rateActual[a]);
        }
        chunk.column[kColumns - 1][offset] = static_cast<float>(s.tipErrorMm);
        if (m_runs.empty() || m_runs.back().line != s.line || m_runs.back().state != s.state)
            m_runs.push_back(Run{m_size, s.line, s.state});
        ++m_size;
    }
    updatePyramid();
}

double SampleHistory::time(std::size_t i) const
{
    return m_chunks[i >> kChunkShift]->time[i & (kChunkSize - 1)];
}

float SampleHistory::value(int channel, std::size_t i) const
{
    const Chunk &chunk = *m_chunks[i >> kChunkShift];
    const std::size_t offset = i & (kChunkSize - 1);
    if (channel < kActuators)
        return chunk.column[channel][offset] + chunk.column[kActuators + channel][offset];
    return chunk.column[channel - kActuators][offset];
}

std::size_t SampleHistory::runIndex(std::size_t i) const
{
    const auto it
        = std::upper_bound(m_runs.begin(), m_runs.end(), i,
                           [](std::size_t index, const Run &r) { return index < r.first; });
    return static_cast<std::size_t>(it - m_runs.begin()) - 1;
}

std::uint32_t SampleHistory::line(std::size_t i) const
{
    return m_runs[runIndex(i)].line;
}

control::MachineState SampleHistory::state(std::size_t i) const
{
    return m_runs[runIndex(i)].state;
}

std::size_t SampleHistory::lowerBound(double t) const
{
    std::size_t lo = 0, hi = m_size;
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (time(mid) < t)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

std::size_t SampleHistory::upperBound(double t) const
{
    std::size_t lo = 0, hi = m_size;
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (time(mid) <= t)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

MinMax SampleHistory::rawMinMax(int channel, std::size_t begin, std::size_t end) const
{
    float lo = kInf, hi = -kInf;
    while (begin < end) {
        const Chunk &chunk = *m_chunks[begin >> kChunkShift];
        const std::size_t offset = begin & (kChunkSize - 1);
        const std::size_t stop = std::min(kChunkSize, offset + (end - begin));
        // Comparisons written so that a NaN (a sample without a value) is skipped.
        if (channel < kActuators) {
            const float *actual = chunk.column[channel].data();
            const float *error = chunk.column[kActuators + channel].data();
            for (std::size_t k = offset; k < stop; ++k) {
                const float v = actual[k] + error[k];
                if (v < lo)
                    lo = v;
                if (v > hi)
                    hi = v;
            }
        } else {
            const float *column = chunk.column[channel - kActuators].data();
            for (std::size_t k = offset; k < stop; ++k) {
                const float v = column[k];
                if (v < lo)
                    lo = v;
                if (v > hi)
                    hi = v;
            }
        }
        begin += stop - offset;
    }
    return MinMax{lo, hi};
}

void SampleHistory::updatePyramid()
{
    for (int level = 0; level < kLevels; ++level) {
        const std::size_t block = levelBlock(level);
        Level &current = m_levels[level];
        std::size_t done = current.block[0].size();
        while ((done + 1) * block <= m_size) {
            for (int ch = 0; ch < kChannels; ++ch) {
                MinMax mm;
                if (level == 0) {
                    mm = rawMinMax(ch, done * block, (done + 1) * block);
                } else {
                    mm = emptyMinMax();
                    const MinMaxArray &below = m_levels[level - 1].block[ch];
                    for (std::size_t k = done * kLevelFactor; k < (done + 1) * kLevelFactor; ++k)
                        merge(mm, below[k]);
                }
                current.block[ch].push_back(mm);
            }
            ++done;
        }
    }
}

MinMax SampleHistory::minMax(int channel, std::size_t begin, std::size_t end) const
{
    MinMax result = emptyMinMax();
    end = std::min(end, m_size);
    while (begin < end) {
        // The largest complete pyramid block that starts here and fits in the range.
        bool used = false;
        for (int level = kLevels - 1; level >= 0; --level) {
            const std::size_t block = levelBlock(level);
            const std::size_t index = begin / block;
            if (begin % block == 0 && begin + block <= end
                && index < m_levels[level].block[channel].size()) {
                merge(result, m_levels[level].block[channel][index]);
                begin += block;
                used = true;
                break;
            }
        }
        if (!used) {
            // Raw samples up to the next level-0 boundary (or the end).
            const std::size_t stop = std::min(end, (begin / kLevel0Block + 1) * kLevel0Block);
            merge(result, rawMinMax(channel, begin, stop));
            begin = stop;
        }
    }
    return result;
}

std::size_t SampleHistory::decimate(int channel, double t0, double t1, int buckets,
                                    std::vector<HistoryPoint> &out) const
{
    out.clear();
    if (m_size == 0 || !(t0 <= t1))
        return 0;
    buckets = std::max(buckets, 1);
    std::size_t first = lowerBound(t0);
    if (first > 0)
        --first;
    std::size_t last = upperBound(t1); // exclusive
    if (last < m_size)
        ++last;
    if (first >= last)
        return last;
    const std::size_t count = last - first;
    const std::size_t maxBuckets = static_cast<std::size_t>(buckets);

    if (count <= 2 * maxBuckets) {
        out.reserve(count);
        for (std::size_t i = first; i < last; ++i) {
            const float v = value(channel, i);
            if (!std::isnan(v))
                out.push_back(HistoryPoint{time(i), v});
        }
        return last;
    }

    std::size_t bucket = 2;
    while (bucket * maxBuckets < count)
        bucket *= 2;
    out.reserve(2 * (count / bucket + 2));
    double previous = std::numeric_limits<double>::quiet_NaN();
    std::size_t reach = last;
    for (std::size_t begin = first / bucket * bucket; begin < last; begin += bucket) {
        const std::size_t end = std::min(begin + bucket, m_size);
        reach = std::max(reach, end);
        const MinMax mm = minMax(channel, begin, end);
        if (mm.empty())
            continue;
        const double t0Bucket = time(begin);
        const double t1Bucket = time(end - 1);
        const double lo = mm.min, hi = mm.max;
        if (end - begin == 1 || lo == hi) {
            out.push_back(HistoryPoint{t0Bucket, lo});
            if (t1Bucket > t0Bucket)
                out.push_back(HistoryPoint{t1Bucket, lo});
            previous = lo;
            continue;
        }
        // Start with the extreme nearer to where the line comes from: a smooth signal then
        // keeps its shape, and only true excursions draw vertical strokes.
        const bool minFirst
            = std::isnan(previous) || std::abs(previous - lo) <= std::abs(previous - hi);
        out.push_back(HistoryPoint{t0Bucket, minFirst ? lo : hi});
        out.push_back(HistoryPoint{t1Bucket, minFirst ? hi : lo});
        previous = minFirst ? hi : lo;
    }
    return reach;
}

std::size_t SampleHistory::memoryBytes() const
{
    std::size_t bytes = m_chunks.size() * sizeof(Chunk)
                        + m_chunks.capacity() * sizeof(std::unique_ptr<Chunk>)
                        + m_runs.capacity() * sizeof(Run);
    for (const Level &level : m_levels)
        for (const MinMaxArray &blocks : level.block)
            bytes += blocks.capacityBytes();
    return bytes;
}

std::string SampleHistory::csvHeader()
{
    std::string h = "t_s,line,state";
    for (int a = 1; a <= kActuators; ++a) {
        const std::string n = std::to_string(a);
        h += ",l" + n + "_des_mm,l" + n + "_act_mm,l" + n + "_err_mm,r" + n + "_des_mmps,r" + n
             + "_act_mmps";
    }
    h += ",tip_err_mm\n";
    return h;
}

void SampleHistory::appendCsvRows(std::string &out, std::size_t begin, std::size_t end) const
{
    end = std::min(end, m_size);
    if (begin >= end)
        return;
    std::size_t run = runIndex(begin);
    for (std::size_t i = begin; i < end; ++i) {
        while (run + 1 < m_runs.size() && m_runs[run + 1].first <= i)
            ++run;
        const Chunk &chunk = *m_chunks[i >> kChunkShift];
        const std::size_t offset = i & (kChunkSize - 1);
        appendNumber(out, chunk.time[offset]);
        out += ',';
        appendNumber(out, m_runs[run].line);
        out += ',';
        out += control::machineStateName(m_runs[run].state);
        for (int a = 0; a < kActuators; ++a) {
            const float actual = chunk.column[a][offset];
            const float error = chunk.column[kActuators + a][offset];
            const float values[5]
                = {actual + error, actual, error, chunk.column[2 * kActuators + a][offset],
                   chunk.column[3 * kActuators + a][offset]};
            for (float v : values) {
                out += ',';
                appendNumber(out, v);
            }
        }
        out += ',';
        appendNumber(out, chunk.column[kColumns - 1][offset]);
        out += '\n';
    }
}

} // namespace hexamill::ui
