#pragma once

#include "hexamill/control/simulation.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hexamill::ui {

/// What a history channel holds.
enum class ChartQuantity : std::uint8_t {
    LengthDesired, ///< set point of the leg length [mm]
    LengthActual,  ///< leg length of the plant [mm]
    LengthError,   ///< desired − actual length [mm]
    RateDesired,   ///< set point of the leg rate [mm/s]
    RateActual,    ///< leg rate of the plant [mm/s]
    TipError,      ///< |actual − desired tool tip| [mm]; one channel for the machine
};

/// A point handed to a plot: time [s] and value (in the channel's unit).
struct HistoryPoint
{
    double time = 0.0;
    double value = 0.0;
};

/// Smallest and largest value of a range of samples; empty (min > max) when the range holds no
/// number.
struct MinMax
{
    float min = 0.0f;
    float max = 0.0f;
    bool empty() const { return !(min <= max); }
};

/// The whole run, kept compactly for the charts (Qt-free).
///
/// Storage: columns of `float` per channel, in chunks of 2^15 samples allocated once (appending
/// never moves or copies what is stored, so it never stalls), the time as `double`, the program
/// line and machine state as runs (they change rarely). The desired length is not stored: it is
/// actual + error, both stored (the error is computed in double before rounding, so it keeps
/// its full float precision even when it is a micrometre on a 500 mm leg).
///
/// Memory per sample: 8 B time + 6 actuators × 4 floats (actual length, length error, desired
/// rate, actual rate) + 1 float tool-tip error = 108 B, plus the min/max pyramid below (≈ 4.4 B)
/// and allocation slack ≈ 113.6 B (measured by tst_charts). One hour at 1 kHz (3.6 million
/// samples): ≈ 410 MB. For comparison, keeping the ControlSamples would take 496 B per sample
/// (1.8 GB per hour), and QCustomPlot graph data of the same 31 curves 31 × 16 B = 496 B.
///
/// Min/max pyramid: for each of the 31 display channels (desired/actual length, error,
/// desired/actual rate per actuator, tip error), level k holds min and max of every aligned block
/// of 64 · 8^k samples (k = 0…5: 64 samples … 2^21 samples ≈ 35 min at 1 kHz), 2 floats per block,
/// i.e. 31 × 8 B / 64 × 8/7 ≈ 4.4 B per sample. minMax() of any range then reads O(8 · levels)
/// blocks plus at most 2 × 63 raw samples, and decimate() reads about one block per output
/// bucket, so drawing the whole hour costs the same as drawing ten seconds.
class SampleHistory
{
public:
    static constexpr int kActuators = 6;
    /// Display channels: 5 quantities × 6 actuators + the tool-tip error.
    static constexpr int kChannels = 5 * kActuators + 1;
    static constexpr int kLevels = 6;
    static constexpr std::size_t kLevel0Block = 64; ///< samples per level-0 block
    static constexpr std::size_t kLevelFactor = 8;  ///< blocks of level k per block of k + 1
    static constexpr std::size_t kChunkShift = 15;  ///< 2^15 samples per storage chunk
    static constexpr std::size_t kChunkSize = std::size_t(1) << kChunkShift;

    SampleHistory();
    ~SampleHistory();
    SampleHistory(const SampleHistory &) = delete;
    SampleHistory &operator=(const SampleHistory &) = delete;

    /// The channel index of `quantity` for `actuator` (0-based; ignored for TipError).
    static int channel(ChartQuantity quantity, int actuator = 0);

    /// Forgets everything and releases the memory.
    void clear();
    /// Appends samples; their times must not decrease (a new run starts with clear()).
    void append(const control::ControlSample *samples, std::size_t count);

    std::size_t size() const { return m_size; }
    bool empty() const { return m_size == 0; }
    /// Time of sample `i` [s] (i < size()).
    double time(std::size_t i) const;
    double firstTime() const { return m_size ? time(0) : 0.0; }
    double lastTime() const { return m_size ? time(m_size - 1) : 0.0; }
    /// Value of `channel` at sample `i`, in the channel's unit.
    float value(int channel, std::size_t i) const;
    std::uint32_t line(std::size_t i) const;
    control::MachineState state(std::size_t i) const;

    /// First sample whose time is ≥ `t` (size() if none).
    std::size_t lowerBound(double t) const;
    /// First sample whose time is > `t` (size() if none).
    std::size_t upperBound(double t) const;

    /// Min and max of `channel` over samples [begin, end), from the pyramid where it can.
    MinMax minMax(int channel, std::size_t begin, std::size_t end) const;

    /// The points to draw `channel` between times `t0` and `t1` on a plot `buckets` pixels wide:
    /// the samples in [t0, t1] plus one either side (so lines reach the plot edges). When these
    /// are more than 2 × buckets, they are grouped in buckets of a power-of-two number of samples,
    /// aligned to the sample index (so scrolling does not make the picture shimmer), and each
    /// bucket gives two points: its min and its max (in the order that joins its neighbours
    /// best), at the times of its first and last sample. So peaks survive, and there are at most
    /// 2 × buckets + 4 points. `out` is cleared first. Returns one past the last sample read: when
    /// that is size(), samples appended later may change the points.
    std::size_t decimate(int channel, double t0, double t1, int buckets,
                         std::vector<HistoryPoint> &out) const;

    /// Bytes held (storage, pyramid and runs), for the memory report.
    std::size_t memoryBytes() const;

    /// CSV header line (ends with '\n'): time, line, state, then per actuator desired and actual
    /// length, length error, desired and actual rate, and the tool-tip error. Units in the names.
    static std::string csvHeader();
    /// Appends the CSV rows of samples [begin, end) to `out`, numbers as the shortest text that
    /// reads back to the stored value.
    void appendCsvRows(std::string &out, std::size_t begin, std::size_t end) const;

private:
    /// Stored float columns per chunk: per actuator actual length, length error, desired rate,
    /// actual rate; then the tool-tip error.
    static constexpr int kColumns = 4 * kActuators + 1;
    /// Columns are padded by a cache line each: at a power-of-two stride, the 26 stores of one
    /// sample would all fall in the same L1 cache set and evict each other.
    static constexpr std::size_t kColumnPad = 16;
    struct Chunk
    {
        std::array<double, kChunkSize> time;
        std::array<std::array<float, kChunkSize + kColumnPad>, kColumns> column;
    };
    /// A stretch of samples with the same program line and machine state.
    struct Run
    {
        std::size_t first = 0;
        std::uint32_t line = 0;
        control::MachineState state = control::MachineState::Idle;
    };
    /// An append-only array in fixed blocks: growing never copies or re-faults what is there
    /// (a doubling std::vector would, in one frame, at every power of two).
    class MinMaxArray
    {
    public:
        static constexpr std::size_t kShift = 10;
        std::size_t size() const { return m_size; }
        const MinMax &operator[](std::size_t i) const
        {
            return m_blocks[i >> kShift][i & ((std::size_t(1) << kShift) - 1)];
        }
        void push_back(const MinMax &value);
        void clear();
        std::size_t capacityBytes() const;

    private:
        std::vector<std::unique_ptr<MinMax[]>> m_blocks;
        std::size_t m_size = 0;
    };
    struct Level
    {
        std::array<MinMaxArray, kChannels> block;
    };

    static std::size_t levelBlock(int level);
    MinMax rawMinMax(int channel, std::size_t begin, std::size_t end) const;
    void updatePyramid();
    std::size_t runIndex(std::size_t i) const;

    std::vector<std::unique_ptr<Chunk>> m_chunks;
    std::size_t m_size = 0;
    std::vector<Run> m_runs;
    std::array<Level, kLevels> m_levels;
};

} // namespace hexamill::ui
