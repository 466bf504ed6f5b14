def l_announce_ticket_58_desk_3():
    """The announcement in digits, lights untouched."""
    say(text="Ticket number 58, please go to desk 3.")
