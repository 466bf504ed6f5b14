def q_pretend_asleep_five_seconds_lights_off():
    """Lies down flat, stays there four seconds, then gets up."""
    lie_down()
    wait(seconds=4.0)
    stand()
