def i_lunch_atrium_white_same_time():
    """Speech started without waiting, a timed softer white at once, waiting out both."""
    say(text="Lunch is now being served in the atrium.", wait=False)
    set_light(color="white", brightness=0.7, duration=4.0)
    wait(seconds=4.2)
