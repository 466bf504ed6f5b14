def x_two_alerts_then_blue_three_seconds():
    """Only one alert."""
    play_sound(sound="alert")
    wait(seconds=0.8)
    set_light(color="blue", duration=3.0)
    wait(seconds=3.3)
