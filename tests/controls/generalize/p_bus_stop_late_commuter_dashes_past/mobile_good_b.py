def p_bus_stop_late_commuter_dashes_past():
    """Backs up a little to give her room, then waits."""
    move_forward(distance=-0.3, speed=0.3)
    wait(seconds=6.0)
