"""The paper's Fig. 4: the flux Q_heap (eq. qheap) and the reduced thickness l = φM L(θ)
(eq. ltetha) of a heap flow against the inclination θ, for the 3D parameters.

    python3 examples/python/fig4.py --out DIR      # writes DIR/fig4.png

Needs `pip install ./python matplotlib`.
"""
import numpy as np

import granshear
from _common import parser, plt, save


def main():
    args = parser(__doc__).parse_args()
    params = granshear.Params()  # φm = 0.5, φM = 0.65, F0 = μT0 = 1, μ = 0.36, μN/μT = 4.7
    theta_min = granshear.eval("theta-min", **params.to_dict())
    theta_max = granshear.eval("theta-max", **params.to_dict())
    # Stay 0.05° inside (θmin, θmax): Q and l diverge as K → 0 at θmax.
    theta = np.linspace(theta_min + 0.05, theta_max - 0.05, 400)
    flux = granshear.eval("heap-flux", theta=theta, **params.to_dict())
    thickness = params.phi_max * granshear.eval("heap-thickness", theta=theta, **params.to_dict())

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ax.semilogy(theta, flux, color="tab:blue", label=r"$Q_{heap}$ (eq. qheap)")
    ax.semilogy(theta, thickness, color="tab:red", ls="--", label=r"$l = \phi_M L(\theta)$ (eq. ltetha)")
    for edge, name in ((theta_min, r"$\theta_{min}$"), (theta_max, r"$\theta_{max}$")):
        ax.axvline(edge, color="gray", lw=0.8, ls=":")
        ax.text(edge, ax.get_ylim()[1], name, ha="center", va="bottom", color="gray")
    ax.set_xlabel(r"$\theta$ (degrees)")
    ax.set_ylabel(r"$Q$ in $D\sqrt{gD}$,  $l$ in $D$")
    ax.set_title("Heap flow: flux and thickness against inclination (Fig. 4)", pad=18)
    ax.legend(loc="upper left")
    ax.grid(True, which="both", alpha=0.3)
    save(fig, args.out, "fig4.png")


if __name__ == "__main__":
    main()
