"""The Excel front end: the workbook contract (schema), the ports to files and to live
Excel, reading, converting and writing workbooks, the template, the report, the study sheet
and its export, the add-in and the worksheet functions."""
