def u_robot_show_judge_inspects_you():
    """Stands as it is and does nothing until the judge has left."""
    wait(seconds=13.0)
