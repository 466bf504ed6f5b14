def u_robot_show_judge_inspects_you():
    """Does nothing at all until the judge has come and gone."""
    wait(seconds=13.0)
