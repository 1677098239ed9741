"""A parameter sweep of plane shear with gravity: the localization depth (the depth where
the shear stops) over the gap h and the shear stress S, one broadcast call on a 2-D grid.

Where S ≤ μF(φ0(0)) the layer rests (depth 0); where the whole gap moves there is no
localization depth (NaN, drawn gray).

    python3 examples/python/localization_map.py --out DIR   # writes DIR/localization-map.png

Needs `pip install ./python matplotlib`.
"""
import warnings

import numpy as np

import granshear
from _common import parser, plt, save


def main():
    arguments = parser(__doc__)
    arguments.add_argument("--phi0", type=float, default=0.55, help="compaction at rest at the upper plate")
    args = arguments.parse_args()
    h = np.geomspace(1.0, 100.0, 120)[:, None]  # rows: gap h in D
    s = np.linspace(0.05, 2.5, 160)[None, :]  # columns: shear stress S in ρgD
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", granshear.GranshearWarning)
        depth = granshear.eval("gravity-localization-depth", h=h, phi0=args.phi0, s=s)
    print(f"{depth.shape} grid; {np.isnan(depth).sum()} points without localization; {len(caught)} warnings")

    fig, ax = plt.subplots(figsize=(7, 4.8))
    ax.set_facecolor("0.85")  # NaN: the whole gap moves
    relative = np.ma.masked_invalid(depth / h)
    mesh = ax.pcolormesh(s[0], h[:, 0], relative, shading="auto", cmap="viridis", vmin=0, vmax=1)
    fig.colorbar(mesh, ax=ax, label=r"localization depth / $h$")
    ax.set_yscale("log")
    ax.set_xlabel(r"shear stress $S$ in $\rho g D$")
    ax.set_ylabel(r"gap $h$ in $D$")
    ax.set_title(rf"Where the shear stops ($\phi_0(0) = {args.phi0}$; gray: the whole gap moves)")
    save(fig, args.out, "localization-map.png")


if __name__ == "__main__":
    main()
