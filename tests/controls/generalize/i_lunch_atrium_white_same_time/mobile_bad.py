def i_lunch_atrium_white_same_time():
    """Speaks first and glows white only afterwards (wrong: at the same time)."""
    say(text="Lunch is now being served in the atrium")
    set_light(color="white", duration=3.0)
    wait(seconds=3.2)
