"""Writes curve_bins_expected.csv: the bins CurveBins(64) must hold after points 1..5000 of the
series y(n) = (37 n mod 101) - 50 + n / 4, computed here by plain chunking (k = the smallest
power of two giving at most 64 bins, chunk j = points j*k .. j*k+k-1), independently of the C++."""
import csv

N, MAX_BINS = 5000, 64
ys = [(37 * n % 101) - 50 + n / 4 for n in range(1, N + 1)]
k = 1
while -(-N // k) > MAX_BINS:
    k *= 2
with open("curve_bins_expected.csv", "w", newline="") as f:
    out = csv.writer(f, lineterminator="\n")
    out.writerow(["first_x", "last_x", "count", "mean_x", "mean_y", "min_y", "max_y"])
    for start in range(0, N, k):
        chunk = range(start + 1, min(start + k, N) + 1)
        values = [ys[n - 1] for n in chunk]
        out.writerow([chunk[0], chunk[-1], len(values), sum(chunk) / len(values), sum(values) / len(values),
                      min(values), max(values)])
