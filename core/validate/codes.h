#pragma once

/// The diagnostic codes of the validation stage (Diagnostic::code): stable identifiers that
/// reports, the UI and tools match on (documented in README). Every code validation emits is
/// listed here, and only here.

namespace hexamill::validate::codes {

inline constexpr char kStrokeMax[] = "stroke.max";         ///< error: a leg beyond its maximum
inline constexpr char kStrokeMin[] = "stroke.min";         ///< error: a leg below its minimum
inline constexpr char kJointBase[] = "joint.base";         ///< error: a base joint over its limit
inline constexpr char kJointPlatform[] = "joint.platform"; ///< error: a platform joint over it
inline constexpr char kRateStrict[] = "rate.strict";   ///< error (strict): F asks a leg too much
inline constexpr char kSingularity[] = "singularity";  ///< error: condition number over the limit
inline constexpr char kClearance[] = "clearance";      ///< error: two legs too close
inline constexpr char kFeedLimited[] = "feed.limited"; ///< warning: an actuator slowed the feed
inline constexpr char kStockSyntax[] = "stock.syntax"; ///< warning: a STOCK comment unread
inline constexpr char kStockSize[] = "stock.size";     ///< warning: a STOCK size missing or <= 0
inline constexpr char kStockRepeated[] = "stock.repeated";      ///< warning: a second STOCK comment
inline constexpr char kStockBelowTable[] = "stock.below-table"; ///< warning: stock in the table
inline constexpr char kStockOutOfReach[] = "stock.out-of-reach"; ///< warning: top not reachable
inline constexpr char kTruncated[] = "report.truncated"; ///< note: more of one code not listed

} // namespace hexamill::validate::codes
