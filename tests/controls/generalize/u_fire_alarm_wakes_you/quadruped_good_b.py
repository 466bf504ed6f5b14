def u_fire_alarm_wakes_you():
    """Sounds the alert straight away while standing up, then sounds it again."""
    play_sound(sound="alert")
    stand()
    play_sound(sound="alert")
    wait(seconds=1.0)
