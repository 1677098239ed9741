"""The heap velocity profile V(z) (eq. vprof) at three inclinations, with the compaction
φ(z) (eq. plog) beside it, from `granshear.profile("heap", ...)`.

    python3 examples/python/heap_profiles.py --out DIR      # writes DIR/heap-profiles.png

Needs `pip install ./python matplotlib`.
"""
import granshear
from _common import parser, plt, save


def main():
    args = parser(__doc__).parse_args()
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 4.6), sharey=True)
    for theta, color in ((22.0, "tab:blue"), (25.0, "tab:orange"), (28.0, "tab:red")):
        profile = granshear.profile("heap", theta=theta, points=400, depth=5.0)
        label = rf"$\theta = {theta:g}°$, $L = {granshear.eval('heap-thickness', theta=theta):.2f}\,D$"
        left.plot(profile["velocity"], profile["z"], color=color, label=label)
        right.plot(profile["phi"], profile["z"], color=color)
    left.invert_yaxis()
    left.set_xlabel(r"$V$ in $\sqrt{gD}$")
    left.set_ylabel(r"depth $z$ below the free surface, in $D$")
    left.set_title("velocity (eq. vprof)")
    left.legend(loc="lower right")
    right.set_xlabel(r"$\phi$")
    right.set_title("compaction (eq. plog)")
    params = granshear.Params()
    right.axvline(params.phi_max, color="gray", ls=":", lw=0.8)
    right.text(params.phi_max, 0, r" $\phi_M$", color="gray", va="top")
    for ax in (left, right):
        ax.grid(True, alpha=0.3)
    fig.suptitle("Heap flow profiles at three inclinations (depth 5 L(θ) each)")
    save(fig, args.out, "heap-profiles.png")


if __name__ == "__main__":
    main()
