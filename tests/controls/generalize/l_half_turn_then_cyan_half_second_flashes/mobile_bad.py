def l_half_turn_then_cyan_half_second_flashes():
    """Half a turn, then the 2 Hz blink pattern for two seconds (wrong: flashes of a quarter second, not half)."""
    rotate(angle=math.pi)
    set_light(color="cyan", pattern="blink", duration=2.0)
    wait(seconds=2.0)
