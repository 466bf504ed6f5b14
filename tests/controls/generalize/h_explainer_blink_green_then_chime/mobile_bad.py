def h_explainer_blink_green_then_chime():
    """Green flashes, but it chimes while they are still talking (wrong: only once they finish)."""
    wait(seconds=2.0)
    set_light(color="green", pattern="blink", duration=1.0)
    wait(seconds=4.0)
    set_light(color="green", pattern="blink", duration=1.0)
    play_sound(sound="chime")
    wait(seconds=4.0)
