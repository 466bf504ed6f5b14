def k_red_four_seconds_then_off():
    """Red for only two seconds (wrong duration: 4 seconds)."""
    set_light(color="red", duration=2.0)
    wait(seconds=2.5)
