def i_lunch_atrium_white_same_time():
    """White on, the announcement, white off."""
    set_light(color="white")
    say(text="Lunch is now being served in the atrium")
    lights_off()
