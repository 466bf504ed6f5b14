def l_half_turn_then_cyan_half_second_flashes():
    """Half a turn left; once still, four half-second cyan flashes."""
    rotate(angle=math.pi)
    for i in range(4):
        set_leds(color="cyan")
        wait(seconds=0.5)
        leds_off()
        wait(seconds=0.5)
