def t_battery_twenty_percent_blink_orange():
    """Says it first and blinks afterwards (wrong: the blink goes with the words)."""
    say(text="My battery is down to 20 percent.")
    set_light(color="orange", pattern="blink", duration=2.0)
    wait(seconds=2.0)
