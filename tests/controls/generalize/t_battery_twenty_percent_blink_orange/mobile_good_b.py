def t_battery_twenty_percent_blink_orange():
    """A timed orange blink with the words inside it."""
    set_light(color="orange", pattern="blink", duration=4.0)
    wait(seconds=0.3)
    say(text="Heads up: battery at twenty percent.")
    wait(seconds=1.0)
