def l_announce_ticket_58_desk_3():
    """A chime-free announcement in words, after making sure the light is off."""
    lights_off()
    say(text="Attention please. Now serving ticket number fifty-eight at desk three.")
