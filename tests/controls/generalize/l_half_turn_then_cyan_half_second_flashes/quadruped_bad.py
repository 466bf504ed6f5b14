def l_half_turn_then_cyan_half_second_flashes():
    """Flashes cyan four times first and only then turns (wrong order: as soon as you've stopped)."""
    for i in range(4):
        set_leds(color="cyan")
        wait(seconds=0.5)
        leds_off()
        wait(seconds=0.4)
    rotate(angle=math.pi)
