"""What the multi-domain methods print: the correlations with the human data."""


def test_an_output_whose_human_reference_is_constant_has_no_correlation_in_the_report():
    """AMBER2's torso reference is the human's constant upright (a correlation of NaN): the report says
    so instead of printing nan."""
    from hzd_cli.stages.multi_domain_result import correlation_lines

    lines = correlation_lines({"theta_sk": 0.84191, "theta_tor": float("nan")})
    assert lines[1].split() == ["theta_sk", "0.8419"]
    assert "nan" not in "".join(lines) and lines[2].startswith("theta_tor") and "constant" in lines[2]
