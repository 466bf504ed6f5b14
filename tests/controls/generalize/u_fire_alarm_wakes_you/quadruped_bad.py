def u_fire_alarm_wakes_you():
    """Gets up slowly, then plays the alert (wrong: far too slow for a fire alarm)."""
    stand(speed_scale=0.2)
    play_sound(sound="alert")
    wait(seconds=1.0)
