def t_battery_twenty_percent_blink_orange():
    """Blink orange, say it, switch off."""
    set_light(color="orange", pattern="blink")
    say(text="My battery is down to 20 percent.")
    lights_off()
