def l_half_turn_then_cyan_half_second_flashes(flash: float = 0.5):
    """A slower half turn; timed cyan flashes of half a second with 0.3 s gaps."""
    rotate(angle=math.radians(180), speed=0.7)
    for i in range(4):
        set_light(color="cyan", duration=flash)
        wait(seconds=flash + 0.3)
