def d_alarm_wake_ready():
    """Stand up and play the happy sound."""
    stand(speed_scale=0.6)
    play_sound(sound="happy")
    wait(seconds=1.0)
