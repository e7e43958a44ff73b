// kdl_stats.hpp - the summary figures of the KDL peers (kdl_pose.cpp, kdl_path.cpp):
// median, mean, 99th percentile and maximum of per-target times, computed one way for both.
#ifndef SWARMIK_KDL_STATS_HPP
#define SWARMIK_KDL_STATS_HPP

#include <algorithm>
#include <cmath>
#include <vector>

struct kdl_stats {
    double median, mean, p99, max;
};

// The figures of v (not empty): the median of an even count is the mean of the middle two;
// p99 is the smallest value with at least 99 % of v at or below it; max the largest.
static inline kdl_stats kdl_summarize(const std::vector<double> &v)
{
    std::vector<double> s = v;
    std::sort(s.begin(), s.end());
    size_t m = s.size();
    double mean = 0;
    for (double x : v)
        mean += x;
    kdl_stats r;
    r.mean = mean / static_cast<double>(m);
    r.median = m % 2 ? s[m / 2] : 0.5 * (s[m / 2 - 1] + s[m / 2]);
    r.max = s[m - 1];
    r.p99 = s[std::min(m - 1, static_cast<size_t>(std::ceil(0.99 * static_cast<double>(m))) - 1)];
    return r;
}

#endif
