"""The outcome of every run over two parameters of the study, one marker per outcome."""

STYLE = {"walked across": ("tab:green", "o"), "turned over": ("tab:red", "x"), "failed": ("k", "s"),
         "error": ("tab:purple", "^")}


def plot_outcomes(table, x, y, path, title="", log_x=False, log_y=False):
    """table: the results DataFrame; x, y: parameter columns; writes a PNG to `path`."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    for name in (x, y):
        if name not in table.columns:
            raise ValueError("plot: '%s' is not a column of the results (%s)" % (name, ", ".join(table.columns)))
    fig, ax = plt.subplots(figsize=(7, 4))
    for outcome, (colour, marker) in STYLE.items():
        rows = table[table["outcome"] == outcome]
        if len(rows):
            ax.scatter(rows[x], rows[y], c=colour, marker=marker, label="%s (%d)" % (outcome, len(rows)))
    if log_x:
        ax.set_xscale("log")
    if log_y:
        ax.set_yscale("log")
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.set_title(title or "%d runs" % len(table))
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=4, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
