def l_announce_ticket_58_desk_3():
    """Announces it while glowing white to draw attention (wrong: keep the light off)."""
    set_light(color="white")
    say(text="Ticket number 58 is now being served at desk 3.")
    lights_off()
