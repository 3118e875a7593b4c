"""Figure style: symbols in the papers' notation."""

from hzd_cli.stages.figures.style import symbol


def test_symbols_follow_the_papers_notation():
    assert symbol("theta_sk") == r"$\theta_{\mathrm{sk}}$"
    assert symbol("p_hip_lin") == r"$\delta p_{\mathrm{hip}}$"
    assert symbol("theta_nsk", dot=True) == r"$\dot{\theta}_{\mathrm{nsk}}$"
    assert symbol("stance_knee") == "stance knee"
