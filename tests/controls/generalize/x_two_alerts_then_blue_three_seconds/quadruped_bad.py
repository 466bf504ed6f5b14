def x_two_alerts_then_blue_three_seconds():
    """Leaves the blue light on at the end instead of going dark."""
    play_sound(sound="alert")
    wait(seconds=0.8)
    play_sound(sound="alert")
    wait(seconds=0.7)
    set_leds(color="blue")
    wait(seconds=3.0)
