#pragma once

#include <array>
#include <cstdint>

namespace feint::sim {

/// The adaptive budget: how many of the configured expansions the next tick may spend, set from
/// what planning costs on this machine, measured every tick, rather than from how long the last
/// tick happened to take.
///
/// A plan phase's time is modelled as a fixed part (every avatar's tree takes its threats,
/// however little it grows), a cost per node expansion and a cost per node visited by commits
/// and re-scores. The three are fitted by recursive least squares over the ticks, older ticks
/// weighing less (a memory of about `kMemoryTicks`). A tick may then spend `plan_share` of its
/// period, less the other phases' smoothed time: what is left after the fixed part and the
/// visits the tick is known to bring (the commits it prepares, and re-scores as they average),
/// buys expansions. So the commits of a crowd that falls due together come out of that tick's
/// growth, and a slow tick moves the fit by its share of the memory and no more (its excess
/// over the prediction is clipped): the budget does not swing with the spikes its own work
/// makes.
class AdaptiveBudget {
  public:
    static constexpr double kMemoryTicks = 120.0;

    /// `period_s`: the tick period; `plan_share`: the share of it planning may take.
    AdaptiveBudget(double period_s, double plan_share);

    /// After a tick: the plan phase's seconds and work (`commit_visits` of its `visits` came
    /// with the commits it prepared), and the other phases' seconds.
    void observe(double plan_s, std::int64_t expansions, std::int64_t visits,
                 std::int64_t commit_visits, double other_s);

    /// The factor (0 to 1) to apply to `full_expansions`, the configured expansions of a tick
    /// in all, when the tick's commits will visit about `commit_visits` nodes, so that the plan
    /// phase is predicted to fit its share. Until the model has seen a few ticks, what gives
    /// kWarmupExpansions.
    double scale(std::int64_t full_expansions, double commit_visits) const;

    /// Nodes the trees may walk a tick to take new threats (each a walk per rocket taken and a
    /// re-score), after the commits' `commit_visits`: half of what the plan phase's share leaves
    /// after its fixed part, the rest being kept for growth. Unbounded until the model has seen
    /// a few ticks.
    double threatAllowance(double commit_visits) const;

    double fixedSeconds() const { return m_theta[0]; }
    double secondsPerExpansion() const { return m_theta[1] / kScale; }
    double secondsPerVisit() const { return m_theta[2] / kScale; }

  private:
    static constexpr double kScale = 1000.0;  // work enters the fit in thousands
    static constexpr int kWarmupTicks = 8;
    static constexpr double kWarmupExpansions = 1000.0;

    double m_period_s;
    double m_plan_share;
    std::array<double, 3> m_theta{0.0, 0.0,
                                  0.0};  // fixed s, s per 1000 expansions, per 1000 visits
    std::array<double, 9> m_p{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};  // covariance
    double m_other_visits = 0.0;  // smoothed visits per tick besides the prepared commits'
    double m_other_s = 0.0;
    int m_ticks = 0;
};

}  // namespace feint::sim
