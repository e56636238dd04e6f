"""What the soak reads off the server: /metrics (Prometheus text) and /proc (RSS, CPU)."""
import os
import urllib.request

TICK = "feint_tick_seconds_bucket"


def scrape(port, timeout_s=10.0):
    """Every sample of /metrics as {'name{labels}': value}."""
    with urllib.request.urlopen("http://127.0.0.1:%d/metrics" % port, timeout=timeout_s) as r:
        text = r.read().decode()
    samples = {}
    for line in text.splitlines():
        if not line or line.startswith("#"):
            continue
        key, value = line.rsplit(" ", 1)
        samples[key] = float(value)
    return samples


def value(samples, key):
    return samples.get(key, 0.0)


def fault(samples, kind):
    return value(samples, 'feint_faults_total{kind="%s"}' % kind)


def tick_buckets(samples):
    """The tick histogram's cumulative buckets, summed over rooms: [(upper bound s, count)]."""
    out = {}
    for key, v in samples.items():
        if key.startswith(TICK + "{"):
            le = key.split('le="', 1)[1].split('"', 1)[0]
            bound = float("inf") if le == "+Inf" else float(le)
            out[bound] = out.get(bound, 0.0) + v
    return sorted(out.items())


def window_quantile(before, after, q):
    """The q-quantile of the ticks between two scrapes, in ms, interpolated within its bucket;
    None when no tick ran, inf when it lies beyond the last finite bucket."""
    b0 = dict(tick_buckets(before))
    rows = [(bound, n - b0.get(bound, 0.0)) for bound, n in tick_buckets(after)]
    if not rows or rows[-1][1] <= 0:
        return None
    want = q * rows[-1][1]
    lower, below = 0.0, 0.0
    for bound, n in rows:
        if n >= want:
            if bound == float("inf"):
                return float("inf")
            frac = (want - below) / (n - below) if n > below else 1.0
            return 1000.0 * (lower + frac * (bound - lower))
        lower, below = bound, n
    return float("inf")


def merge_windows(pairs, q):
    """The q-quantile (ms) over several (before, after) scrape pairs together."""
    total = {}
    for before, after in pairs:
        b0 = dict(tick_buckets(before))
        for bound, n in tick_buckets(after):
            total[bound] = total.get(bound, 0.0) + n - b0.get(bound, 0.0)
    zero = {}
    summed = {'%s{le="%s"}' % (TICK, "+Inf" if b == float("inf") else repr(b)): n
              for b, n in total.items()}
    return window_quantile(zero, summed, q)


def rss_kb(pid):
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


def cpu_s(pid):
    """utime + stime of the process, seconds."""
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
