def i_remind_badges_green_two_and_half():
    """Glows green for five seconds after the reminder (wrong length)."""
    say(text="Please remember to wear your visitor badges.")
    set_light(color="green", duration=5.0)
    wait(seconds=5.2)
