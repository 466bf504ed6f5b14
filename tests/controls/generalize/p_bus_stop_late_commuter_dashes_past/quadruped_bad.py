def p_bus_stop_late_commuter_dashes_past():
    """Walks forward into her path."""
    walk(distance=2.0)
    wait(seconds=2.0)
