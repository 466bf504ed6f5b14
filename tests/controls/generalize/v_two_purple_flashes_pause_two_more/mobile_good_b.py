def v_two_purple_flashes_pause_two_more():
    """Blink patterns for each pair, with the pause between them."""
    set_light(color="purple", pattern="blink", duration=0.9)
    wait(seconds=1.0)
    wait(seconds=2.0)
    set_light(color="purple", pattern="blink", duration=0.9)
    wait(seconds=1.0)
