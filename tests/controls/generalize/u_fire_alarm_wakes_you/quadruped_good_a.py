def u_fire_alarm_wakes_you():
    """Stands up at full speed and plays the alert sound."""
    stand(speed_scale=1.0)
    play_sound(sound="alert")
    wait(seconds=1.0)
