def f_wake_quietly_office():
    """Stand up, slowly, silently."""
    stand(speed_scale=0.4)
