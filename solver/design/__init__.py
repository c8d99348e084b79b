"""The design service: one design case through the check, the critical train, the interaction
study and the verdict, and the rules a design applies, each named once."""
