def u_fire_alarm_wakes_you():
    """Plays the alert at once, gets its head up quickly, and keeps warning with a red blink and another alert."""
    play_sound(sound="alert")
    look_forward(speed=2.0)
    set_light(color="red", pattern="blink", duration=3.0)
    wait(seconds=1.0)
    play_sound(sound="alert")
    wait(seconds=2.0)
