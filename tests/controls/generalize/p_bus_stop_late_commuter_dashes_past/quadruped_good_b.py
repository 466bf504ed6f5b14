def p_bus_stop_late_commuter_dashes_past():
    """Steps back a little and waits."""
    walk(distance=-0.4, speed=0.3)
    wait(seconds=6.0)
