def l_half_turn_then_cyan_half_second_flashes():
    """Half a turn at 0.8 rad/s, a short settle, then timed half-second flashes."""
    rotate(angle=3.1416, speed=0.8)
    for i in range(4):
        set_leds(color="cyan", duration=0.5)
        wait(seconds=0.9)
