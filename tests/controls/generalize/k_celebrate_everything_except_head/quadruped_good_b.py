def k_celebrate_everything_except_head():
    """Colour waves, two chimes and a half turn each way, the body level throughout."""
    set_leds(color="cyan", pattern="wave")
    play_sound(sound="chime")
    rotate(angle=math.pi, speed=1.2)
    play_sound(sound="chime")
    rotate(angle=-math.pi, speed=1.2)
    set_leds(color="yellow", pattern="blink", duration=1.5)
    wait(seconds=1.5)
