def x_two_alerts_then_blue_three_seconds():
    """Two alerts, then a 3 s blue glow that goes out by itself."""
    play_sound(sound="alert")
    wait(seconds=0.8)
    play_sound(sound="alert")
    wait(seconds=0.7)
    set_light(color="blue", duration=3.0)
    wait(seconds=3.3)
